"""Every figure of the book: which chapter shows it, the call that makes it, and the command that remakes them all.

:data:`ENTRIES` lists the book's figures in reading order, each with the chapter's figure label (``fig-beta0``),
the chapter, and the exact code that makes it: a few lines of set-up (loading stored data, building a model) and
one call of a function of :mod:`cartilage.site.figures` with its parameters spelled out. The same code is

* shown on the book's gallery page (``book/gallery.md``, next to the figure as the chapter stored it and the
  chapter's caption, read from the chapter notebook by :func:`captions`);
* run by ``python -m cartilage figures [--out DIR] [--only LABEL ...]``, which writes every figure as PNG and PDF
  (:func:`make_all`).

``tests/test_gallery.py`` checks that the entries are exactly the figures of the chapters, each made by the same
function, and runs the command on a subset.
"""

from __future__ import annotations

import base64
import json
import time
from dataclasses import dataclass
from pathlib import Path

from .. import store

__all__ = ["Entry", "ENTRIES", "BOOK", "entry", "make", "make_all", "captions", "stored_png", "stored_narrow_png",
           "write_images", "page_text", "write_page", "check_request", "FORMATS", "IMAGES"]

#: the book's chapters
BOOK = store.BOOK


@dataclass(frozen=True)
class Entry:
    """One figure of the book: ``label`` (the chapter's ``fig-...`` name), ``chapter`` (notebook stem),
    ``call`` (one call of a :mod:`cartilage.site.figures` function) and ``setup`` (code run before it)."""

    label: str
    chapter: str
    call: str
    setup: str = ""

    @property
    def function(self) -> str:
        """The name of the :mod:`cartilage.site.figures` function that makes the figure."""
        return self.call.split("(", 1)[0].removeprefix("figures.")

    @property
    def code(self) -> str:
        """The code a reader runs to make the figure (imports included)."""
        import re

        body = "\n".join(part for part in (self.setup, self.call) if part)
        used = [name for name in _IMPORTABLE if re.search(rf"\b{name}\b", body)]
        lines = body.splitlines()
        other_imports = [line for line in lines if line.startswith("import ")]
        rest = [line for line in lines if not line.startswith("import ")]
        froms = [f"from {module} import {', '.join(n for n in used if _IMPORTABLE[n] == module)}"
                 for module in dict.fromkeys(_IMPORTABLE[n] for n in used)]
        return "\n".join([*other_imports, *froms, *rest])


#: the names of ``cartilage`` an entry's code may use (imported when it does)
_IMPORTABLE = ({name: "cartilage" for name in ("ContactModel", "RampLoad", "StepLoad", "cases", "physical",
                                               "reference")}
               | {"figures": "cartilage.site"}
               | {name: "cartilage.studies" for name in ("biphasic", "finite_strain", "presets", "thin_layer",
                                                       "verification")}
               | {"creep": "cartilage.studies.biphasic"})

_BIPHASIC = "validation, contact, checks = biphasic.load()  # stored FE runs: python -m cartilage data biphasic"
_CREEP = "rows, records = creep.load()  # stored FE runs: python -m cartilage data biphasic-cases"
_MODEL = "cases.DEFAULT"  # ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0), cartilage/cases.py
_FIRST = "cases.FIRST_ORDER"  # the same with eps = 0.05
_TIMES = "times=(0.0, 1.0, 3.0, 10.0)"
_PRESETS = "data = presets.load()  # stored runs: python -m cartilage data presets"
_VERIFICATION = "data, _ = verification.load()  # stored runs: python -m cartilage data verification"

ENTRIES: tuple[Entry, ...] = (
    Entry("fig-problem", "formulation", "figures.problem_schematic()"),
    Entry("fig-gap-readings", "formulation", "figures.gap_readings(R=1.0, strain=0.15)"),
    Entry("fig-preset-contacts", "joints", 'figures.preset_contacts(data["presets"])',
          _PRESETS),
    Entry("fig-preset-effects", "joints", 'figures.preset_effects(data["presets"])',
          _PRESETS),
    Entry("fig-identity-convergence", "identities",
          "figures.identity_convergence(m, StepLoad(1.0), runs=runs.values())",
          "import numpy as np\n"
          "m = cases.IDENTITIES  # the default case with eps = 0.1\n"
          "t = np.linspace(0, 2, 11)\n"
          "runs = {n: reference.solve(m, StepLoad(1.0), t, nodes=n) for n in (20, 40, 80)}"),
    Entry("fig-beta0", "zero-order", "figures.beta0_curve(n=200)"),
    Entry("fig-growing-ellipse", "zero-order", f"figures.growing_ellipse({_MODEL}, StepLoad(1.0), {_TIMES})"),
    Entry("fig-pressure-profiles", "zero-order", f"figures.pressure_profiles({_MODEL}, StepLoad(1.0), {_TIMES})"),
    Entry("fig-approach", "zero-order",
          f'figures.approach_and_semi_axis({_MODEL}, {{"step F = 1": StepLoad(1.0), '
          '"ramp to F = 1 at t = 2, then hold": RampLoad(0.5, t_hold=2.0)})'),
    Entry("fig-first-order-coefficients", "first-order", f"figures.first_order_coefficients({_FIRST}, StepLoad(1.0))"),
    Entry("fig-first-order-contours", "first-order",
          f"figures.first_order_contours({_FIRST}, StepLoad(1.0), times=(0.0, 1.0, 10.0))"),
    Entry("fig-eps-sensitivity", "first-order", "figures.eps_sensitivity(e1s=(0.3, 0.6, 1.0), e2s=(0.5, 1.0, 1.5))"),
    Entry("fig-errors-delta", "verification", 'figures.asymptotic_errors(data, "delta")',
          _VERIFICATION),
    Entry("fig-errors-peak", "verification", 'figures.asymptotic_errors(data, "peak")',
          _VERIFICATION),
    Entry("fig-errors-aspect", "verification", 'figures.asymptotic_errors(data, "aspect")',
          _VERIFICATION),
    Entry("fig-theta-effect", "verification", "figures.theta_effect()"),
    Entry("fig-thin-layer-errors", "thin-layer", "figures.thin_layer_errors(rows)",
          "rows, _ = thin_layer.load()  # stored peer comparison: python -m cartilage data thin-layer"),
    Entry("fig-tangential-schematic", "tangential", "figures.tangential_schematic()"),
    Entry("fig-finite-strain-verification", "tangential", "figures.finite_strain_verification(rows)",
          "rows, result = finite_strain.load()  # stored FE runs: python -m cartilage data finite-strain"),
    Entry("fig-tangential-changes", "tangential", "figures.tangential_changes(rows, h_over_a=0.1)",
          "rows, result = finite_strain.load()  # stored FE runs: python -m cartilage data finite-strain"),
    Entry("fig-surface-kinematics", "tangential", 'figures.surface_kinematics(result, strain=0.01, model="linear")',
          "rows, result = finite_strain.load()  # stored FE runs: python -m cartilage data finite-strain"),
    Entry("fig-creep-drainage", "creep", "figures.creep_drainage()"),
    Entry("fig-biphasic-validation", "creep", "figures.biphasic_validation(validation, checks)", _BIPHASIC),
    Entry("fig-biphasic-creep-identical", "creep", 'figures.biphasic_creep(records, case="identical")', _CREEP),
    Entry("fig-biphasic-creep-unequal", "creep", 'figures.biphasic_creep(records, case="unequal")', _CREEP),
    Entry("fig-biphasic-profiles", "creep",
          'figures.biphasic_profiles(records, case="identical", h_over_a=0.05, times=(0.0, 1.0, 3.0))', _CREEP),
    Entry("fig-biphasic-errors", "creep", 'figures.biphasic_errors(rows, quantity="delta")', _CREEP),
)


def entry(label: str) -> Entry:
    """The entry of a figure label; a clear error for an unknown one."""
    for e in ENTRIES:
        if e.label == label:
            return e
    raise KeyError(f"label: {label!r} is not a figure of the book; valid labels: {', '.join(e.label for e in ENTRIES)}")


def make(label: str):
    """Run an entry's code and return its :class:`matplotlib.figure.Figure`."""
    e = entry(label)
    namespace: dict = {}
    exec(compile(e.code, f"<{e.label}>", "exec"), namespace)  # the code the gallery shows, nothing else
    return eval(compile(e.call, f"<{e.label}>", "eval"), namespace)


FORMATS = ("png", "pdf", "svg")


def check_request(labels, formats) -> None:
    """KeyError for an unknown label, ValueError for a format other than :data:`FORMATS` (any case)."""
    for label in labels or ():
        entry(label)
    bad = [f for f in formats if f.lower() not in FORMATS]
    if bad or not formats:
        raise ValueError(f"formats: {bad or list(formats)} not supported; choose from {', '.join(FORMATS)}")


def make_all(out, labels=None, formats=("png", "pdf"), dpi: int = 150, progress=print) -> list:
    """Make the figures ``labels`` (default: all) and save each as ``out/<label>.<format>``, and its narrow variant
    (for a phone: :class:`cartilage.site.figures.BookFigure`) as ``out/<label>-narrow.<format>``; returns the paths.
    ``progress`` receives one line per figure (``None``: silent)."""
    formats = tuple(f.lower() for f in formats)
    check_request(labels, formats)
    chosen = [entry(label) for label in labels] if labels else list(ENTRIES)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for i, e in enumerate(chosen, 1):
        start = time.perf_counter()
        fig = make(e.label)
        variants = {"": fig} | ({"-narrow": fig.narrow_variant()} if getattr(fig, "narrow_variant", None) else {})
        for suffix, figure in variants.items():
            for fmt in formats:
                path = out / f"{e.label.removeprefix('fig-')}{suffix}.{fmt}"
                with store.replacing(path, binary=True) as f:  # whole or not at all
                    figure.savefig(f, format=fmt, dpi=dpi, bbox_inches="tight")  # as the chapters show it
                paths.append(path)
        if progress:
            progress(f"[{i:2d}/{len(chosen)}] {e.label:30s} {e.function:26s} {time.perf_counter() - start:5.1f} s"
                     f"  -> {out / e.label.removeprefix('fig-')}.{{{','.join(formats)}}}")
    return paths


def _notebook(chapter: str, book=None) -> dict:
    return json.loads((Path(book or BOOK) / f"{chapter}.ipynb").read_text(encoding="utf-8"))


def _figure_cells(chapter: str, book=None) -> dict:
    """``{label: cell}`` of the cells of a chapter that carry a figure label (``mystnb.figure.name``)."""
    out = {}
    for cell in _notebook(chapter, book)["cells"]:
        name = cell.get("metadata", {}).get("mystnb", {}).get("figure", {}).get("name")
        if name:
            out[name] = cell
    return out


def chapter_figures(book=None) -> dict:
    """``{label: (chapter, function)}`` of every labelled figure of the chapter notebooks, read from the
    notebooks: the function is the :mod:`cartilage.site.figures` call of the cell's last line."""
    out = {}
    for path in sorted(Path(book or BOOK).glob("*.ipynb")):
        if path.stem == "gallery":
            continue
        for label, cell in _figure_cells(path.stem, book).items():
            last = "".join(cell["source"]).strip().splitlines()[-1]
            out[label] = (path.stem, last.split("(", 1)[0].strip().removeprefix("figures."))
    return out


def captions(book=None) -> dict:
    """``{label: caption}`` as the chapters print them."""
    return {e.label: _figure_cells(e.chapter, book)[e.label]["metadata"]["mystnb"]["figure"]["caption"]
            for e in ENTRIES}


def stored_png(label: str, book=None) -> bytes:
    """The PNG of a figure as its chapter notebook stores it (``make notebooks`` writes it)."""
    e = entry(label)
    cell = _figure_cells(e.chapter, book).get(label)
    if cell is None:
        raise KeyError(f"label: {label!r} is no longer a figure of {e.chapter}.ipynb")
    for output in cell.get("outputs", []):
        png = output.get("data", {}).get("image/png")
        if png:
            return base64.b64decode("".join(png) if isinstance(png, list) else png)
    raise ValueError(f"{e.chapter}.ipynb stores no image for {label}: run make notebooks")


def stored_narrow_png(label: str, book=None):
    """The PNG of a figure's narrow variant (its panels stacked, for a phone) as its chapter notebook stores it, in
    the ``<picture>`` of the cell's HTML output (:func:`cartilage.site.figures.picture`); None for a figure without
    one."""
    import re

    e = entry(label)
    for output in _figure_cells(e.chapter, book)[label].get("outputs", []):
        page = output.get("data", {}).get("text/html")
        if page:
            page = "".join(page) if isinstance(page, list) else page
            found = re.search(r'<source [^>]*srcset="data:image/png;base64,([^"]+)"', page)
            return base64.b64decode(found.group(1)) if found else None
    raise ValueError(f"{e.chapter}.ipynb stores no HTML for {label}: run make notebooks")


def write_images(out) -> list:
    """Write every figure's stored PNG (:func:`stored_png`) as ``out/<label>.png``, and its narrow variant where it
    has one as ``out/<label>-narrow.png``, for the gallery page; the book's Sphinx extension
    ``book/_ext/gallery_images.py`` calls it into the built book, so the page holds no copy."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for e in ENTRIES:
        path = out / f"{e.label}.png"
        path.write_bytes(stored_png(e.label))
        paths.append(path)
        narrow = stored_narrow_png(e.label)
        if narrow is not None:
            path = out / f"{e.label}-narrow.png"
            path.write_bytes(narrow)
            paths.append(path)
    return paths


GALLERY_INTRO = """# Gallery of figures

Every figure of the book, in reading order, as its chapter shows it, with the chapter's caption and the code that
makes it: one call of a function of `cartilage.site.figures`, with its parameters. To make them all again, as PNG and
PDF files, run

```bash
python -m cartilage figures --out figures        # all of them, with a progress line per figure
python -m cartilage figures --only fig-beta0 --formats png
python -m cartilage figures --list               # labels, chapters and calls
```

The images on this page are the ones the chapters store (this page runs no solver); the code under each is
the code the command runs, and `tests/test_gallery.py` checks that each entry is made by the same function as
the chapter's figure."""


#: where the built book holds the gallery's images (book/_ext/gallery_images.py writes them), relative to its pages
IMAGES = "../_static/gallery"


def page_text(book=None) -> str:
    """The gallery page (``book/gallery.md``): a heading, the chapter's caption, the code per figure and the image
    the chapter stores, referred to in the built book (:data:`IMAGES`), not copied into the page."""
    titles = {}
    for e in ENTRIES:
        nb = _notebook(e.chapter, book)
        titles[e.chapter] = next(("".join(c["source"]).splitlines()[0][2:] for c in nb["cells"]
                                  if c["cell_type"] == "markdown" and "".join(c["source"]).startswith("# ")),
                                 e.chapter)
    caps = captions(book)
    parts = [GALLERY_INTRO]
    for e in ENTRIES:
        parts.append(f"## {titles[e.chapter]}: `{e.function}`\n\n{{numref}}`{e.label}` of {{doc}}`{e.chapter}`. "
                     f"{caps[e.label]}\n\nMade by `cartilage.site.figures.{e.function}`:\n\n```python\n{e.code}\n```"
                     f"\n\n{_picture(e, book)}")
    return "\n\n".join(parts) + "\n"


def _picture(e: Entry, book=None) -> str:
    """The gallery's image of an entry: the chapter's stored figure, and on a phone its narrow variant if it has one
    (the window width at which the chapters switch, :data:`cartilage.site.figures.NARROW_MEDIA`)."""
    import html

    from .figures import NARROW_MEDIA

    img = f'<img src="{IMAGES}/{e.label}.png" alt="{html.escape(e.label)}" class="gallery-figure">'
    if stored_narrow_png(e.label, book) is None:
        return img
    return (f'<picture><source media="{NARROW_MEDIA}" srcset="{IMAGES}/{e.label}-narrow.png">'
            f"{img}</picture>")


def write_page(path=None) -> Path:
    """Write the gallery page ``book/gallery.md`` (:func:`page_text`)."""
    path = Path(path or BOOK / "gallery.md")
    store.write_text(path, page_text())
    return path
