"""The stored outputs of the chapters print no digit that another machine would print differently.

nbval compares stored outputs as text on every machine that runs ``make test``; twice a fresh machine failed
where ours passed, on residuals of 1e-15 printed as digits. This test reads every stored output (what nbval
compares: streams, ``text/plain``, ``text/latex``, ``text/markdown`` and ``text/html`` without its scripts) and
fails on

* a number in scientific notation of magnitude below 1e-12 that is not a bound (``< 1e-13``): at that size a
  quantity of order one is round-off (double precision carries 16 digits);
* a number printed with more than 10 significant digits: the last of 16 digits is round-off, and digit 11 is
  still close enough to it that a rounding boundary can fall either way on another machine.

Executing the chapters under another machine's arithmetic (``make test-notebooks``, ``tools/other_machine.py``)
catches the rest: digits that depend on the last bits of a computation without being this small.
"""

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parent.parent / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
_SCRIPT = re.compile(r"<script.*?</script>", re.S)
#: a decimal number, with its sign, mantissa and exponent; not part of a word or of a longer number
_NUMBER = re.compile(r"(?<![\w.])(?P<bound>[<≤]\s*)?[-+−]?(?P<mantissa>\d+\.\d+|\d+)(?:[eE](?P<exponent>[-+−]?\d+))?"
                     r"(?![\w.])")


def _texts(cell):
    for output in cell.get("outputs", []):
        if "text" in output:
            yield "".join(output["text"])
        for kind, value in output.get("data", {}).items():
            if kind in ("text/plain", "text/latex", "text/markdown", "text/html"):
                text = "".join(value) if isinstance(value, list) else str(value)
                yield _SCRIPT.sub("", text) if kind == "text/html" else text


def problems(text: str) -> list:
    """What in ``text`` another machine may print otherwise (see the module docstring)."""
    found = []
    for m in _NUMBER.finditer(text):
        mantissa, exponent = m.group("mantissa"), m.group("exponent")
        digits = mantissa.replace(".", "").lstrip("0")
        if "." in mantissa and len(digits) > 10:
            found.append(f"{m.group(0)!r}: {len(digits)} significant digits")
        if exponent is not None and not m.group("bound"):
            value = float(mantissa) * 10.0 ** int(exponent.replace("−", "-"))
            if 0 < value < 1e-12:
                found.append(f"{m.group(0)!r}: round-off size, print it as a bound (cartilage.site.report.below)")
    return found


def test_the_rules_see_round_off():
    """The rules themselves, on what the old outputs printed and on what the book prints now."""
    assert problems("step         4.8e-16   1.4e-15") and problems("library 6.462704887385")
    assert problems("3.0e-14")
    assert not problems("step         < 1e-13   < 1e-13")
    assert not problems("delta = 0.753503, eps = -9.21e-12 m^2/Pa, t = 1e6, 381680 unknowns, 5.447984808")


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_no_stored_output_prints_round_off(notebook):
    cells = json.loads(notebook.read_text())["cells"]
    found = [f"cell {i}: {p}" for i, cell in enumerate(cells) for text in _texts(cell) for p in problems(text)]
    assert not found, "\n".join(found)


def test_numbers_in_tables_are_written_as_a_reader_writes_them():
    """report.sci against hand-written values: a power of ten with superscripts and no-break spaces outside 0.01 to
    10 000, plain figures inside; a value that is not a number is refused."""
    from cartilage.site import report

    nb = "\u00a0"
    assert report.sci(5.6e14) == f"5.6{nb}×{nb}10¹⁴"
    assert report.sci(4.08e-4, 3) == f"4.08{nb}×{nb}10⁻⁴"
    assert report.sci(-4.53e-12) == f"-4.5{nb}×{nb}10⁻¹²"
    assert report.sci(2454) == "2500" and report.sci(2454, 4) == "2454" and report.sci(0.421) == "0.42"
    assert report.sci(0.0) == "0"
    with pytest.raises(ValueError, match="value"):
        report.sci(float("nan"))


def test_a_table_keeps_its_caption_above_its_scrolling_box():
    """report.table_html: the caption before the box that scrolls (div.table-box), the table inside it."""
    from cartilage.site import report

    html = report.table_html(["a"], [["1"]], caption="what the table shows")
    assert html.index('<p class="table-caption">what the table shows</p>') < html.index('<div class="table-box">')
    assert html.index('<div class="table-box">') < html.index("<table") and html.endswith("</table></div>")
    assert "<caption>" not in html


def test_tables_are_html_with_their_titles_on_every_cell():
    """report.table_html: one header cell per title, each body cell labelled with its title (for a reader's tools,
    the header may be scrolled out of view), tags stripped from the label; a row of the wrong length is refused."""
    from cartilage.site import report

    html = report.table_html(["F/F<sub>thin</sub>", "case"], [["1.04", "P"]])
    assert html.count("<th>") == 2 and '<td data-label="F/Fthin">1.04</td>' in html
    with pytest.raises(ValueError):
        report.table_html(["a", "b"], [["1"]])


#: the longest line of a plain-text output: the cell output's column at 1280 px (figures.COLUMN_PX, 672 px) holds
#: 77 characters of the book's 14 px monospace font (8.4 px a character, 32 px of padding; measured in Chromium);
#: a longer line scrolls sideways
TEXT_COLUMNS = 77
#: what a Python repr looks like in an output: a constructor call with keywords, a dict or list literal of the code
_REPR = re.compile(r"\b[A-Z]\w*\((?:\w+=)|\{'\w+': |\[\{|^<\w[\w.]* object at 0x|\bnp\.float64\(|array\(\[", re.M)
#: a table printed as text: three or more lines that split into columns at " | "
_TEXT_TABLE = re.compile(r"(?:^.*\S\s+\|\s+\S.*\n){3,}", re.M)


def _shown(cell):
    """The outputs a reader sees, as text: the HTML where there is HTML, else the plain text (widgets' states and
    the outputs the book removes are not shown)."""
    if set(cell["metadata"].get("tags", [])) & {"remove-output", "remove-cell"}:
        return
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if "text" in output:
            yield "text", "".join(output["text"])
        elif "text/html" in data:
            yield "html", _SCRIPT.sub("", "".join(data["text/html"]))
        elif "text/plain" in data and not {"image/png", "text/latex", "text/markdown"} & set(data):
            yield "text", "".join(data["text/plain"])


def layout_problems(kind: str, text: str) -> list:
    """What a reader should not see in an output: a Python repr, a text line wider than the column, a text table."""
    found = [f"a Python repr: {m.group(0)!r}" for m in _REPR.finditer(re.sub(r"<[^>]+>", "", text))]
    if kind == "text":
        found += [f"a line of {len(line)} characters (the column holds {TEXT_COLUMNS})" for line in text.splitlines()
                  if len(line) > TEXT_COLUMNS]
        found += [f"a table as text (make it report.show_table): {m.group(0).splitlines()[0]!r}"
                  for m in _TEXT_TABLE.finditer(text)]
    return found


def test_the_layout_rules_see_reprs_wide_lines_and_text_tables():
    assert layout_problems("text", "ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0, eps=0.0)")
    assert layout_problems("text", "settings: {'mu': 2.0, 'chi': 1.0}") and layout_problems("text", "x" * 81)
    assert layout_problems("text", "a | b\n1 | 2\n3 | 4\n")
    assert layout_problems("html", "<td>StepLoad(F0=1.0)</td>")
    assert not layout_problems("text", "the book's default case: e₁ = 0.6, e₂ = 0.8, μ = 2, χ = 1, ε = 0")
    assert not layout_problems("html", "<table><tr><td>e<sub>1</sub> = 0.6 | 2</td></tr></table>" + "x" * 200)


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_no_output_a_reader_sees_is_a_repr_a_wide_line_or_a_text_table(notebook):
    cells = json.loads(notebook.read_text())["cells"]
    found = [f"cell {i}: {p}" for i, cell in enumerate(cells) if cell["cell_type"] == "code"
             for kind, text in _shown(cell) for p in layout_problems(kind, text)]
    assert not found, "\n".join(found)


def test_labels_in_computed_html_carry_the_printed_number():
    """report.label: a label of the paper in a computed table, with its printed number (EqFP_new is (2.14) in the
    LaTeX source), as the book's extension writes it in prose; a name that is no label is refused."""
    from cartilage.site import report

    assert report.label("EqFP_new") == '<code>EqFP_new</code><span class="paper-number">\u00a0(2.14)</span>'
    with pytest.raises(KeyError, match="not a label of the paper"):
        report.label("EqFP_old")
