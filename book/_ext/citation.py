"""The way from every page of the book to the code and to a citation: a footer with a "cite this" block, written
from ``CITATION.cff`` (the one place that says how to cite), and a link to the compendium's source, which the build
writes into the book as ``_static/cartilage-source.zip`` (``git archive`` of the commit built; without git the
footer says where the source is instead). The students' build (``hide_solutions``, ``book/_ext/exercises.py``)
writes the students' archive there instead: the same source without the answers (each chapter through
:func:`exercises.strip_notebook`) and without ``tests/``, which check them.

:func:`footer` is the block (tested in ``tests/test_book_ext.py`` against the file); :func:`archive` the zip.
"""

from __future__ import annotations

import html
import json
import os
import subprocess
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: the source archive, relative to the built book
ARCHIVE = "_static/cartilage-source.zip"
#: the folders the students' archive leaves out: the tests check the answers
STUDENTS_OMIT = ("tests/",)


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
    if archive and students:
        source = ('This is the students\' edition, without the answers. <a class="source-link" href="{archive}">'
                  "Download its source</a> (the library <code>cartilage</code>, the chapters as notebooks without "
                  "the solutions, the data); in it, <code>make lab</code> opens the chapters in JupyterLab. The "
                  "tests and the answers are your teacher's.")
    elif archive:
        source = ('<a class="source-link" href="{archive}">Download the source</a> (the library '
                  "<code>cartilage</code>, the chapters as notebooks, the data and the tests); in it, <code>make book"
                  "</code> builds this book and <code>make lab</code> opens the chapters in JupyterLab.")
    elif students:
        source = "This is the students' edition, without the answers; the source, with them, is your teacher's."
    else:
        source = "The source is the repository this book was built from."
    return (f'<div class="cite-this"><p><b>Cite this compendium</b> ({html.escape(cff["message"])})</p>'
            f"<p>{own}</p><p>and the paper: {paper}</p><p>{source}</p></div>")


def archive(outdir: Path, students: bool = False) -> bool:
    """Write the committed source as a zip into the built book (the students' one without answers and tests, module
    docstring); False when this is not a git checkout. The zip is written whole or not at all (a temporary file in
    the same folder, renamed)."""
    target = Path(outdir) / ARCHIVE
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".zip.tmp")
    os.close(fd)
    try:
        subprocess.run(["git", "-C", str(ROOT), "archive", "--format=zip", "--prefix=cartilage/", "-o", tmp, "HEAD"],
                       check=True, capture_output=True)
        if students:
            _strip_archive(Path(tmp))
        mask = os.umask(0o022)  # the usual permissions (0666 less the umask), not mkstemp's 0600: a web server reads it
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, target)
    except (OSError, subprocess.CalledProcessError):
        return False
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return True


def _strip_archive(path: Path) -> None:
    """Rewrite the zip ``path`` for students: every chapter notebook without its answers, no tests."""
    from exercises import strip_notebook

    with zipfile.ZipFile(path) as source:
        members = [(info, source.read(info)) for info in source.infolist()]
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as out:
        for info, data in members:
            inside = info.filename.split("/", 1)[1] if "/" in info.filename else ""
            if inside.startswith(STUDENTS_OMIT):
                continue
            if inside.startswith("book/") and inside.endswith(".ipynb"):
                notebook = strip_notebook(json.loads(data.decode("utf-8")))
                data = (json.dumps(notebook, indent=1, ensure_ascii=False) + "\n").encode("utf-8")
            out.writestr(info, data)


def _inited(app) -> None:
    import yaml

    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    # the students' build (hide_solutions, book/_ext/exercises.py) offers the source without the answers
    students = getattr(app.config, "hide_solutions", False)
    made = app.builder.format == "html" and archive(app.outdir, students)
    app.config.html_context["cite_footer"] = footer(cff, made, students)


def _page(app, pagename, templatename, context, doctree) -> None:
    # the footer's link is relative to the page, as the theme's own links are
    text = app.config.html_context.get("cite_footer", "")
    context["theme_extra_footer"] = text.replace("{archive}", context["pathto"](ARCHIVE, 1))


def setup(app):
    app.connect("builder-inited", _inited)
    app.connect("html-page-context", _page)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
