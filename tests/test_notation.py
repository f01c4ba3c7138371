"""The notation page (book/notation.md) against the chapters: one meaning per symbol, and every symbol that a
chapter defines and uses again is on the page.

A chapter defines a symbol where its prose says "with $X = ...$" or "where $X = ...$" (the book's way of defining
one, read from the chapters' Markdown); a symbol used again in another cell of the same chapter is the chapter's,
not a step's, and belongs on the page. A symbol defined and used within one cell (a fit's variables, a substitution
inside a solution) is local to it. Differential operators (\\nabla, \\Delta, \\partial) are not symbols.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
_MATH = re.compile(r"(\$\$.*?\$\$|\$[^$]+\$)", re.S)
_SYMBOL = r"(\\[A-Za-z]+(?:\{\\?[A-Za-z]+\})?|[A-Za-z])(_\{[^}]*\}|_[A-Za-z0-9])?"
_DEFINITION = re.compile(r"(?:with|where)\s+\$" + _SYMBOL + r"\s*=\s*([^$]+)\$")
_OPERATORS = {r"\nabla", r"\Delta", r"\partial"}


def _rows() -> list[set[str]]:
    """The symbols of each row of the page's tables: the math of the first column, split at commas and equal signs,
    braces and spaces removed ("$x_1, x_2$" is {"x_1", "x_2"})."""
    rows = []
    for line in (BOOK / "notation.md").read_text(encoding="utf-8").splitlines():
        if not line.startswith("| ") or line.startswith("| symbol"):
            continue
        names = set()
        for math in re.findall(r"\$([^$]+)\$", line.split("|")[1]):
            for part in re.split(r",\s*|=", math):
                names.add(re.sub(r"[{} ]", "", re.sub(r"\(.*", "", part)))
        rows.append(names - {""})
    return rows


def _chapters():
    return sorted(p for p in BOOK.glob("*.ipynb"))


def _defined(text: str):
    """The symbols ``text`` defines, as written: "with $X = ...$" or "where $X = ...$", the right side not a bare
    number (that assigns a value) and X not an operator."""
    for m in _DEFINITION.finditer(text):
        if re.search(r"[A-Za-z\\]", m.group(3)) and m.group(1) not in _OPERATORS:
            yield m.group(1) + (m.group(2) or "")


def _definitions(path: Path):
    """(symbol as written, its cell, every Markdown cell) for each definition in a chapter's prose."""
    cells = ["".join(c["source"]) for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
             if c["cell_type"] == "markdown"]
    for i, text in enumerate(cells):
        for raw in _defined(text):
            yield raw, i, cells


def test_the_reading_finds_the_definitions_it_is_for():
    """The rule on a text: a definition is found; a value and an operator are not; the page's rows are read."""
    text = "with $\\ell_n = h_n^2/2\\mu_s$ the layer slides; where $c = 0.5$; with $\\nabla = \\nabla_x$"
    assert list(_defined(text)) == ["\\ell_n"]
    assert {"x_1", "x_2"} in _rows()  # the page's first row, "$x_1, x_2$"


@pytest.mark.parametrize("path", _chapters(), ids=lambda p: p.stem)
def test_a_symbol_a_chapter_defines_and_uses_again_is_on_the_notation_page(path):
    known = set().union(*_rows())
    missing = []
    for raw, i, cells in _definitions(path):
        name = re.sub(r"[{}]", "", raw)
        base = re.sub(r"_.*", "", name)
        if {name, base, base + "_n"} & known:
            continue
        pattern = r"(?<![A-Za-z\\])" + re.escape(raw) + (r"(?![A-Za-z])" if raw[-1].isalpha() else "")
        if any(re.search(pattern, m.group()) for j, t in enumerate(cells) if j != i for m in _MATH.finditer(t)):
            missing.append(raw)
    assert not missing, f"{path.name} defines and uses again, but book/notation.md lacks: {sorted(set(missing))}"


def test_no_symbol_has_two_rows_on_the_notation_page():
    """One meaning per symbol: no symbol stands in the first column of two rows."""
    seen, twice = {}, []
    for k, names in enumerate(_rows()):
        for name in names:
            if name in seen:
                twice.append(name)
            seen[name] = k
    assert not twice, f"book/notation.md gives these symbols two rows: {sorted(set(twice))}"
