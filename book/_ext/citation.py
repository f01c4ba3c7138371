"""The way from every page of the book to the code and to a citation: a footer with a "cite this" block, written
from ``CITATION.cff`` (the one place that says how to cite), and a link to the compendium's source, which the build
writes into the book as ``_static/cartilage-source.zip`` (``git archive`` of the commit built; without git the
footer says where the source is instead).

:func:`footer` is the block (tested in ``tests/test_citation.py`` against the file); :func:`archive` the zip.
"""

from __future__ import annotations

import html
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: the source archive, relative to the built book
ARCHIVE = "_static/cartilage-source.zip"


def _names(authors) -> str:
    names = [a.get("name") or f"{a.get('family-names', '')}, {a.get('given-names', '')}".strip(", ")
             for a in authors]
    return "; ".join(names)


def citations(cff: dict) -> list[str]:
    """The two references of ``CITATION.cff`` as text: the compendium itself, then the paper it executes."""
    own = f"{_names(cff['authors'])} ({str(cff['date-released'])[:4]}). {cff['title']}. Version {cff['version']}."
    paper = cff["preferred-citation"]
    ids = ", ".join(i["value"] for i in paper.get("identifiers", []))
    cited = f"{_names(paper['authors'])} ({paper['year']}). {paper['title']}. {ids}."
    return [own, cited]


def footer(cff: dict, archive: bool, students: bool = False) -> str:
    """The footer's HTML: how to cite the compendium and the paper, and where the source is (in the students'
    build: that the teacher has it, since it holds the answers)."""
    own, paper = (html.escape(c) for c in citations(cff))
    arxiv = next((i["value"].split(":", 1)[1] for i in cff["preferred-citation"].get("identifiers", [])
                  if i["value"].startswith("arXiv:")), None)
    if arxiv:
        paper = paper.replace(f"arXiv:{arxiv}", f'<a href="https://arxiv.org/abs/{arxiv}">arXiv:{arxiv}</a>')
    if archive:
        source = ('<a class="source-link" href="{archive}">Download the source</a> (the library '
                  "<code>cartilage</code>, the chapters as notebooks, the data and the tests); in it, <code>make book"
                  "</code> builds this book and <code>make lab</code> opens the chapters in JupyterLab.")
    elif students:
        source = "This is the students' edition, without the answers; the source, with them, is your teacher's."
    else:
        source = "The source is the repository this book was built from."
    return (f'<div class="cite-this"><p><b>Cite this compendium</b> ({html.escape(cff["message"])})</p>'
            f"<p>{own}</p><p>and the paper: {paper}</p><p>{source}</p></div>")


def archive(outdir: Path) -> bool:
    """Write the committed source as a zip into the built book; False when this is not a git checkout."""
    target = Path(outdir) / ARCHIVE
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        subprocess.run(["git", "-C", str(ROOT), "archive", "--format=zip", "--prefix=cartilage/", "-o", str(target),
                        "HEAD"], check=True, capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        return False
    return True


def _inited(app) -> None:
    import yaml

    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    # the students' build (hide_solutions, book/_ext/exercises.py) offers no source: it holds the answers
    students = getattr(app.config, "hide_solutions", False)
    made = app.builder.format == "html" and not students and archive(app.outdir)
    app.config.html_context["cite_footer"] = footer(cff, made, students)


def _page(app, pagename, templatename, context, doctree) -> None:
    # the footer's link is relative to the page, as the theme's own links are
    text = app.config.html_context.get("cite_footer", "")
    context["theme_extra_footer"] = text.replace("{archive}", context["pathto"](ARCHIVE, 1))


def setup(app):
    app.connect("builder-inited", _inited)
    app.connect("html-page-context", _page)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
