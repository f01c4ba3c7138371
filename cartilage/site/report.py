"""Numbers as the book prints them: never a digit below the noise of the computation that made it.

A stored notebook output is compared as text by nbval on every machine that runs ``make test``. A quantity
that is zero up to rounding (a residual of an exact identity, the difference of two exact routes) prints other
digits on another CPU (another libm, another BLAS kernel, another thread count), so the book prints it as a bound
that the cell asserts: ``below(residual, 1e-13)`` is the text ``"< 1e-13"``, or an AssertionError that names the
value. Quantities above the noise are printed with :func:`significant` figures chosen for the noise.
"""

from __future__ import annotations

import re
from html import escape

import numpy as np

__all__ = ["below", "significant", "sci", "table_html", "show_table", "show_notes", "parameters", "label"]


def below(values, limit: float, what: str = "the value") -> str:
    """``"< limit"`` after checking that every ``|value|`` is below ``limit``; AssertionError otherwise."""
    values = np.abs(np.asarray(values, dtype=float))
    worst = float(np.max(values)) if values.size else 0.0
    if not worst < limit:  # NaN fails too
        raise AssertionError(f"{what} is {worst:.3g}, not below {limit:g}")
    return f"< {limit:.0e}".replace("e-0", "e-").replace("e+0", "e+")


def significant(value: float, noise: float, limit: float | None = None, digits: int = 2) -> str:
    """``value`` with ``digits`` significant figures, or ``"< limit"`` if it is below ``limit`` (default 10 noise).

    ``noise`` is the absolute round-off of the computation; a value within ten times of it is printed as the
    bound, so that no printed digit depends on the machine.
    """
    limit = 10 * noise if limit is None else limit
    if abs(value) < limit:
        return below(value, limit)
    return f"{value:.{digits - 1}e}"


_SUPERSCRIPT = str.maketrans("-0123456789", "\u207b\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079")


def sci(value: float, digits: int = 2) -> str:
    """``value`` with ``digits`` significant figures as a reader writes it: ``5.6 × 10¹⁴``, ``4.1 × 10⁻⁴`` (with
    no-break spaces, so that a narrow table cell does not split it), and
    plainly (``2454``, ``0.42``) from 0.01 to 10 000, where a power of ten adds nothing; never ``5.6e+14``, which
    a table cell may break after the ``e`` on a narrow screen."""
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"value: {value} is not a finite number")
    if value == 0 or 0.01 <= abs(value) < 1e4:
        return f"{float(f'{value:.{digits}g}'):g}"  # rounded to the figures, then without an exponent
    mantissa, exponent = f"{value:.{digits - 1}e}".split("e")
    return f"{mantissa}\u00a0\u00d7\u00a010{str(int(exponent)).translate(_SUPERSCRIPT)}"  # never broken


def table_html(header, rows, css: str = "table", caption: str | None = None) -> str:
    """An HTML table (the book's tables are HTML, never a Python repr): ``header`` a list of column titles,
    ``rows`` lists of cells already formatted as text (HTML allowed), as many as the titles; ``caption`` a line
    above it. The table keeps its rows and columns on every screen: it sits in a box (``div.table-box``) that scrolls
    sideways where the table is wider than the column, with the caption above the box, as wide as the column
    (book/_static/book.css)."""
    head = "".join(f"<th>{h}</th>" for h in header)
    # each cell carries its column's title (for a reader's tools: the header may be scrolled out of view)
    labels = [re.sub(r"<[^>]+>", "", str(h)).replace('"', "&quot;") for h in header]
    body = "".join("<tr>" + "".join(f'<td data-label="{label}">{c}</td>' for label, c in zip(labels, row, strict=True))
                   + "</tr>" for row in rows)
    top = f'<p class="table-caption">{caption}</p>' if caption else ""
    return (f'{top}<div class="table-box"><table class="{css}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody>'
            "</table></div>")


def show_table(header, rows, caption: str | None = None, collapsed: str | None = None) -> None:
    """Display :func:`table_html` in a notebook (the chapters' one way to show a table); with ``collapsed``, inside a
    closed box of that title (the bookkeeping a reader may open: the numbers a chapter cites, as it computes them)."""
    from IPython.display import HTML, display

    html = table_html(header, rows, caption=caption)
    display(HTML(_details(collapsed, html) if collapsed else html))


def _details(title: str, html: str) -> str:
    return f'<details class="bookkeeping"><summary>{escape(title)}</summary>{html}</details>'


def show_notes(title: str, lines) -> None:
    """Display ``lines`` (HTML) as a list inside a closed box titled ``title``: where stored results come from and
    the command that regenerates them, out of the way of the teaching text."""
    from IPython.display import HTML, display

    display(HTML(_details(title, "<ul>" + "".join(f"<li>{line}</li>" for line in lines) + "</ul>")))


def parameters(model) -> str:
    """A dimensionless case in words, as the chapters state it: "e₁ = 0.6, e₂ = 0.8, μ = 2, χ = 1, ε = 0"."""
    names = (("e1", "e₁"), ("e2", "e₂"), ("mu", "μ"), ("chi", "χ"), ("eps", "ε"))
    return ", ".join(f"{symbol} = {getattr(model, name):g}" for name, symbol in names)


def label(name: str) -> str:
    """The paper's label ``name`` as the book cites it in HTML that the chapters compute (a table's cell or title):
    in code type, followed by the number the printed paper shows, as ``book/_ext/paper_numbers.py`` does in prose."""
    from .paper import equation_numbers

    number = equation_numbers().get(name)
    if number is None:
        raise KeyError(f"label: {name!r} is not a label of the paper")
    return f'<code>{name}</code><span class="paper-number">\u00a0({number})</span>'
