"""The printed paper's equation numbers, read from its LaTeX source.

The book cites the paper's equations by their LaTeX ``\\label`` (``EqFP_new``), which the printed paper (arXiv
1503.06206) never shows; it shows numbers, ``(2.14)``. :func:`equation_numbers` computes them from
``paper.tex`` by the rules LaTeX follows for this file: ``\\numberwithin{equation}{section}``, so the counter
restarts at every ``\\section`` (not ``\\section*``, not ``\\subsection``) and an equation prints as
``section.number``; ``equation`` and ``multline`` give one number unless they contain ``\\nonumber``/``\\notag``;
``eqnarray``, ``align`` and ``gather`` give one to every row (rows end at ``\\\\``) without ``\\nonumber``;
starred environments and ``$$ ... $$`` give none; a ``\\label`` takes the number of the row it sits in (in an
``eqnarray``, a label in an unnumbered row takes the number of the next numbered row, as LaTeX's counter is stepped
at the start of every row); ``%`` starts a comment. The appendix of this paper is an ordinary ``\\section``
(Section 6). ``tests/test_paper.py`` checks the result against an independent count.

The result is stored once, with the SHA-256 of the source it came from, in ``book/data/paper-equations.json``
(the data set "paper-equations": ``python -m cartilage data paper-equations``, ``make paper-data``), so that the
book builds on a machine
without the paper's source; :func:`equation_numbers` and :func:`sections` read the stored table unless given a
path. The book's Sphinx extension (``book/_ext/paper_numbers.py``) uses it to print the number after every label
the text cites, and the page "Equations of the paper" lists them all.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from .. import store

__all__ = ["PAPER", "STORED", "DATASET", "equation_numbers", "labels", "sections", "unlabelled", "usage",
           "table_html", "write"]

#: the paper's LaTeX source, shared with the compendium (``../shared/paper/paper.tex`` of the repository)
PAPER = store.ROOT.parent / "shared" / "paper" / "paper.tex"
#: the numbers computed once from :data:`PAPER` (:func:`write`)
STORED = store.path("paper-equations.json")

_ROWS = {"eqnarray", "align", "gather", "flalign", "alignat"}
_SINGLE = {"equation", "multline"}
_TOKEN = re.compile(r"\\section(\*?)\s*\{|\\begin\{(\w+)(\*?)\}|\\end\{(\w+)(\*?)\}|\\label\{()|"
                    r"\\\\(?:\[[^\]]*\])?|\\nonumber|\\notag|\\tag\b")


def _source(path) -> str:
    text = Path(path).read_text(encoding="cp1251", errors="replace")
    # comments: an unescaped % to the end of the line
    return "\n".join(re.sub(r"(?<!\\)%.*", "", line) for line in text.splitlines())


@lru_cache(maxsize=4)
def _scan(path: str):
    text = _source(path)
    section, number, numbers, titles, unlabelled = 0, 0, {}, {}, []
    env = None  # the numbered display environment we are in: (name, rows?)
    row_labels, row_numbered = [], True

    def close_row():
        nonlocal number, row_labels, row_numbered
        if row_numbered:
            number += 1
            unlabelled.append((section, number))
        for label in row_labels:
            # a label in an unnumbered eqnarray row: LaTeX stepped the counter at the row's start, so it shows
            # the number the next numbered row gets
            numbers[label] = (section, number if row_numbered else number + 1)
        row_labels, row_numbered = [], True

    for m in _TOKEN.finditer(text):
        token = m.group(0)
        if token.startswith("\\section"):
            if not m.group(1):
                section, number = section + 1, 0
                titles[section] = _braced(text, m.end())
        elif token.startswith("\\begin"):
            name, star = m.group(2), m.group(3)
            if env is None and not star and name in _ROWS | _SINGLE:
                env, row_labels, row_numbered = name, [], True
        elif token.startswith("\\end"):
            if env is not None and m.group(4) == env and not m.group(5):
                close_row()
                env = None
        elif env is None:
            continue
        elif token.startswith("\\label"):
            row_labels.append(_braced(text, m.end()))  # labels may hold braces: A_{kl}_int_fin
        elif token in ("\\nonumber", "\\notag"):
            row_numbered = False
        elif token.startswith("\\tag"):
            raise ValueError(f"\\tag in {path}: an explicit tag is not handled (near offset {m.start()})")
        elif token.startswith("\\\\") and env in _ROWS:
            close_row()
    # the numbered rows that no label points to (a label in an unnumbered eqnarray row points to the next one)
    unlabelled = [n for n in unlabelled if n not in set(numbers.values())]
    return numbers, titles, unlabelled


def _braced(text: str, start: int) -> str:
    depth, i = 1, start
    while depth and i < len(text):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return " ".join(text[start:i - 1].split())


@lru_cache(maxsize=1)
def _stored() -> dict:
    """The stored table, read once per process (callers copy what they return)."""
    return _load()


def equation_numbers(path=None) -> dict:
    """``{label: "S.N"}`` for every labelled numbered equation of the paper, as the printed paper shows it:
    computed from the LaTeX source at ``path``, or (``path=None``) the table stored from :data:`PAPER`."""
    if path is None:
        return dict(_stored()["numbers"])
    numbers = _scan(str(path))[0]
    return {label: f"{s}.{n}" for label, (s, n) in numbers.items()}


def labels(path=PAPER) -> list:
    """Every ``\\label`` of the source, equation or not, in order of appearance (comments excluded)."""
    text = _source(path)
    return [_braced(text, m.end()) for m in re.finditer(r"\\label\{", text)]


def sections(path=None) -> dict:
    """``{number: title}`` of the numbered sections (from the source at ``path``, or the stored table)."""
    if path is None:
        return {int(k): v for k, v in _stored()["sections"].items()}
    return dict(_scan(str(path))[1])


def unlabelled(path=None) -> list:
    """The numbers the printed paper shows on rows that carry no label (continuation lines of a display): a
    reader who finds one in the PDF will not find it in the book."""
    if path is None:
        return list(_stored()["unlabelled"])
    return [f"{s}.{n}" for s, n in _scan(str(path))[2]]


def sha256(path=PAPER) -> str:
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def compute(progress=None, path=PAPER) -> dict:
    """The numbers and section titles computed from the source at ``path``, with the source's SHA-256."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"path: the paper's LaTeX source {path} does not exist")
    return {"source": "../shared/paper/paper.tex (arXiv 1503.06206)", "sha256": sha256(path),
            "command": store.command("paper-equations"), "numbers": equation_numbers(path),
            "unlabelled": unlabelled(path), "sections": {str(k): v for k, v in sections(path).items()}}


def save(data, folder=None) -> Path:
    """Write ``paper-equations.json`` into ``folder`` (default: the book's)."""
    return store.write_json(store.path(STORED.name, folder), data, ensure_ascii=False)


def write(out_dir, path=PAPER) -> Path:
    """Compute the numbers from the source at ``path`` and store them in ``out_dir/paper-equations.json``."""
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    return save(compute(path=path), out_dir)


def _load(folder=None) -> dict:
    return store.read_json("paper-equations", STORED.name, folder, keys=("numbers", "sections", "unlabelled"))


DATASET = store.register(store.Dataset(
    "paper-equations", (STORED.name,), compute, save, _load, "the printed paper's equation numbers",
    "a second", requires="the paper's LaTeX source ../shared/paper/paper.tex",
    available=lambda: "" if PAPER.exists() else f"the paper's source {PAPER} is not on this machine"))


# --------------------------------------------------------------------------- where the compendium uses each label

ROOT = store.ROOT
#: where a label counts as checked: the tests, and the modules that derive or re-evaluate the paper's equations
#: (sympy derivations and the identities as residuals), which the tests check in turn
VERIFYING = ("tests", "cartilage/symbolic", "cartilage/identities.py")
#: tests that cite labels only to check their printed numbers or the book's pages, not the equations
NOT_VERIFYING = ("test_paper.py", "test_gallery.py")


def _cites(text: str, label: str) -> bool:
    return re.search(r"(?<![A-Za-z0-9_{}])" + re.escape(label) + r"(?![A-Za-z0-9_({])", text) is not None


#: pages that list labels (notation, course outline, gallery, this list) without deriving or using the equations
PAGES_THAT_ONLY_LIST = ("course", "notation", "gallery", "equations")


def _chapters(root: Path) -> dict:
    """``{page name: (title, prose)}`` of the book's chapters: Markdown files and the Markdown cells of notebooks."""
    import json

    out = {}
    for path in sorted((root / "book").glob("*")):
        if path.stem in PAGES_THAT_ONLY_LIST:
            continue
        if path.suffix == ".md":
            text = path.read_text(encoding="utf-8")
        elif path.suffix == ".ipynb":
            cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
            text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        else:
            continue
        title = next((line[2:].strip().replace("`", "") for line in text.splitlines() if line.startswith("# ")),
                     path.stem)
        out[path.stem] = (title, text)
    return out


def _errata(root: Path) -> dict:
    """``{label: "corrected" or "simplified"}`` from the headings of the errata page (its two parts)."""
    text = (root / "book" / "errata.md").read_text(encoding="utf-8")
    status, out = None, {}
    for line in text.splitlines():
        if line.startswith("## "):
            status = {"Errata": "corrected", "Notes": "simplified"}.get(line[3:].split(":")[0].strip())
        elif line.startswith("#") and status:
            for label in re.findall(r"`([^`]+)`", line):
                out.setdefault(label, status)
    return out


def usage(root=ROOT, path=None) -> dict:
    """For every numbered label: ``number``, the chapters that cite it (``pages``: page name to title), and its
    ``status``: "corrected" (an erratum), "simplified" (a note of the errata page: correct, but simpler than
    printed), "verified" (cited by the tests or by the modules that derive or re-evaluate the paper's equations,
    :data:`VERIFYING`), "used" (cited by the library or the book only), "not used"."""
    root = Path(root)
    numbers = equation_numbers(path)
    chapters = _chapters(root)
    errata = _errata(root)
    verifying = "\n".join(p.read_text(encoding="utf-8") for name in VERIFYING
                          for p in ([root / name] if name.endswith(".py") else sorted((root / name).rglob("*.py")))
                          if p.name not in NOT_VERIFYING)
    library = "\n".join(p.read_text(encoding="utf-8") for p in sorted((root / "cartilage").rglob("*.py")))
    out = {}
    for label, number in numbers.items():
        pages = {name: title for name, (title, text) in chapters.items() if f"`{label}`" in text}
        if label in errata:
            status = errata[label]
        elif _cites(verifying, label):
            status = "verified"
        elif pages or _cites(library, label):
            status = "used"
        else:
            status = "not used"
        out[label] = {"number": number, "pages": pages, "status": status}
    return out


def table_html(root=ROOT, path=None) -> str:
    """The page "Equations of the paper": one table per section, a row per label (number, label, the chapters that
    cite it, status). Links are relative to a page of ``book/``."""
    import html

    rows_by_section = {}
    for label, entry in usage(root, path).items():
        section = int(entry["number"].split(".")[0])
        links = ", ".join(f'<a href="{name}.html">{html.escape(title)}</a>' for name, title in entry["pages"].items())
        rows_by_section.setdefault(section, []).append(
            f"<tr><td>({entry['number']})</td><td><code>{html.escape(label)}</code></td>"
            f"<td>{links or '&mdash;'}</td><td>{entry['status']}</td></tr>")
    titles = sections(path)
    parts = []
    for section, rows in rows_by_section.items():
        parts.append(f"<h3>Section {section}: {html.escape(titles[section])}</h3>\n"
                     '<div class="table-box"><table class="table paper-equations"><thead><tr><th>printed</th>'
                     "<th>label</th><th>where the book derives or uses it</th><th>status</th></tr></thead><tbody>\n"
                     + "\n".join(rows) + "\n</tbody></table></div>")
    return "\n".join(parts)
