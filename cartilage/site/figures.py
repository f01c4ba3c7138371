"""Every figure of the book, one function each, and the command that regenerates them.

Each function returns a :class:`matplotlib.figure.Figure` of fixed size and
computes nothing itself: the numbers come from the library. The figures are
made without pyplot, so no global figure registry is touched; in a notebook
they display through the inline backend's formatter. Which chapter shows which
figure, with which parameters, is listed in :mod:`cartilage.site.gallery`; regenerate
all figures as PNG and PDF files with

    python -m cartilage figures --out OUTDIR
"""

from __future__ import annotations

import base64
import functools
import inspect
import io
import re
import struct
import warnings

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter
from scipy.optimize import brentq

from .. import cases, first_order, identities, physical, reference, zero_order
from ..loads import PiecewiseLinearLoad, StepLoad
from ..model import ContactModel
from ..studies import biphasic, finite_strain, presets, thin_layer, verification
from ..studies.biphasic import creep as biphasic_creep_runs
from ..studies.biphasic import exact as biphasic_exact
from . import sliders

ZERO, FIRST = sliders.defaults("zero-order"), sliders.defaults("first-order")

__all__ = [
    "beta0_curve",
    "growing_ellipse",
    "pressure_profiles",
    "approach_and_semi_axis",
    "zero_order_explorer",
    "first_order_coefficients",
    "first_order_contours",
    "eps_sensitivity",
    "first_order_explorer",
    "asymptotic_errors",
    "theta_effect",
    "gap_readings",
    "preset_contacts",
    "preset_effects",
    "physical_explorer",
    "identity_convergence",
    "thin_layer_errors",
    "tangential_changes",
    "surface_kinematics",
    "problem_schematic",
    "finite_strain_verification",
    "tangential_schematic",
    "biphasic_validation",
    "creep_drainage",
    "biphasic_creep",
    "biphasic_profiles",
    "biphasic_errors",
    "BookFigure",
    "picture",
    "png",
    "smallest_text_px",
]

#: the width in CSS pixels of a chapter's figure at a 1280-pixel window (the cell output's column; measured by the
#: browser test), and the smallest text height a reader gets there: a figure wider than COLUMN_PX / 100 inches is
#: scaled down, and its text with it (:func:`smallest_text_px`, checked for every figure by tests/test_gallery.py)
COLUMN_PX = 672
MIN_TEXT_PX = 10.0
#: the same on a phone: the column at a 412-pixel window (measured by the browser test), and the smallest text
#: there. Below NARROW_BELOW_PX of window width the book shows a figure's narrow variant where it has one
#: (:class:`BookFigure`): its panels stacked in one column NARROW_WIDTH inches wide, shown at 0.7 of their size
PHONE_COLUMN_PX = 364
MIN_PHONE_TEXT_PX = 8.0
NARROW_BELOW_PX = 640
#: the media query of a narrow variant's <source> (the chapters' and the gallery's): windows below NARROW_BELOW_PX
NARROW_MEDIA = f"(max-width: {NARROW_BELOW_PX - 0.02}px)"
NARROW_WIDTH = 5.2
#: the resolution of the book's images (the chapters' inline figures): 100 pixels per inch, a point is 100/72 px
DPI = 100
#: the book's figure style: 11-12 pt, which at 100 dpi and at most 9.5 inches wide is 10.8 px or more in the column
STYLE = {"font.size": 12, "axes.titlesize": 12, "axes.labelsize": 12, "legend.fontsize": 11,
         "legend.title_fontsize": 11, "xtick.labelsize": 11, "ytick.labelsize": 11, "lines.linewidth": 1.8}
#: curves are told apart by line style and marker as well as colour (print, colour blindness)
LINESTYLES = ("-", "--", "-.", ":")
MARKERS = ("o", "s", "^", "D", "v")


class BookFigure(Figure):
    """A figure of the book: a :class:`matplotlib.figure.Figure` that, in a notebook, shows as HTML (a ``<picture>``)
    as well as PNG. A window narrower than :data:`NARROW_BELOW_PX` gets the figure's narrow variant where it has one
    (``narrow_variant``: a function that draws it, set by the figure function's decorator for the functions with a
    ``narrow`` parameter), a wider one the figure itself; each image carries the height of its smallest text in the
    image's own pixels (``data-text-px``, ``data-text-px-narrow``), which the browser test scales to what a reader
    sees."""

    narrow_variant = None

    def _repr_html_(self) -> str:
        return picture(self)


def png(fig) -> bytes:
    """The figure as the chapters store it: PNG at :data:`DPI`, cropped to what is drawn (``bbox_inches="tight"``).

    The layout is settled first: constrained layout places the panels anew at each drawing, and the first drawing of
    a figure can differ from every later one by a pixel (measured: fig-first-order-contours is 951 px wide when first
    drawn, 941 px from the second drawing on). A notebook draws a figure more than once (its HTML, then its PNG), so
    the images are those of a settled layout, the same whichever drawing makes them."""
    fig.draw_without_rendering()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI, bbox_inches="tight")
    return buffer.getvalue()


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) in pixels of PNG ``data``, from its header."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("data: not a PNG image")
    return struct.unpack(">II", data[16:24])


def text_height(fig) -> float:
    """The height in the image's own pixels (at :data:`DPI`) of the figure's smallest visible text."""
    from matplotlib.text import Text

    sizes = [t.get_fontsize() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]
    return min(sizes) * DPI / 72


def smallest_text_px(fig, column_px: float = COLUMN_PX) -> float:
    """The height in CSS pixels of the figure's smallest text as a reader sees it in a column ``column_px`` wide:
    :func:`text_height`, scaled down with the image (:func:`png`, cropped as the book stores it) where the image is
    wider than the column."""
    width = png_size(png(fig))[0]
    return text_height(fig) * min(1.0, column_px / width)


def picture(fig) -> str:
    """The HTML of a :class:`BookFigure`: a ``<picture>`` whose ``<source>`` is the narrow variant (for windows
    narrower than :data:`NARROW_BELOW_PX`) where the figure has one, and whose ``<img>`` is the figure itself."""
    def data(image: bytes) -> str:
        return "data:image/png;base64," + base64.b64encode(image).decode("ascii")

    wide = png(fig)
    attributes = f'data-text-px="{text_height(fig):.2f}"'
    source = ""
    if fig.narrow_variant is not None:
        narrow = fig.narrow_variant()
        attributes += f' data-text-px-narrow="{text_height(narrow):.2f}"'
        source = f'<source media="{NARROW_MEDIA}" srcset="{data(png(narrow))}">'
    return f'<picture class="book-figure">{source}<img src="{data(wide)}" alt="" {attributes}></picture>'


def _panels(narrow: bool, size, shape=(1, 1), *, panel_height: float = 3.0, **subplots):
    """A :class:`BookFigure` of ``size`` inches and its panels, ``shape`` = (rows, columns) of them; for the narrow
    variant (``narrow``) the same panels stacked in one column :data:`NARROW_WIDTH` inches wide, ``panel_height``
    inches each (the axes come back in the same arrangement, so that the caller indexes them alike)."""
    rows, cols = shape
    if not narrow:
        fig = BookFigure(figsize=size, layout="constrained")
        return fig, fig.subplots(rows, cols, **subplots)
    fig = BookFigure(figsize=(NARROW_WIDTH, panel_height * rows * cols + 0.6), layout="constrained")
    if "width_ratios" in subplots or "height_ratios" in subplots:
        raise ValueError("narrow: a figure with width_ratios or height_ratios has no stacked variant")
    axes = fig.subplots(rows * cols, 1, **subplots)
    return fig, (axes.reshape(rows, cols) if rows > 1 and cols > 1 else axes)


def _ylabel(fig, axes, text: str, narrow: bool) -> None:
    """The y label of panels that share it: on the first panel of a row, or once beside a stacked column."""
    if narrow:
        fig.supylabel(text, fontsize=STYLE["axes.labelsize"])
    else:
        axes[0].set(ylabel=text)


def _styled(function):
    """Draw a figure function's figure in :data:`STYLE` (tick labels are fixed too: they are made at draw time). A
    function with a ``narrow`` parameter draws its narrow variant when it is true; its figure knows how to draw that
    variant (``BookFigure.narrow_variant``), with the same arguments."""
    narrowable = "narrow" in inspect.signature(function).parameters

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        with matplotlib.rc_context(STYLE):
            fig = function(*args, **kwargs)
        for ax in fig.axes:
            ax.tick_params(labelsize=STYLE["xtick.labelsize"])
        if narrowable and not kwargs.get("narrow"):
            fig.narrow_variant = functools.partial(wrapper, *args, **kwargs, narrow=True)
        return fig
    return wrapper


@_styled
def beta0_curve(n: int = 200):
    """beta0 against e1 (``beta_0_sol``), with the small-e1 asymptote sqrt(3) e1 and the line beta0 = e1."""
    e1 = np.linspace(1e-3, 1.0, n)
    fig = BookFigure(figsize=(5.5, 4.0), layout="constrained")
    ax = fig.subplots()
    ax.plot(e1, zero_order.beta0(e1), label=r"$\beta_0(e_1)$")
    ax.plot(e1, np.sqrt(3) * e1, "--", lw=1, label=r"$\sqrt{3}\,e_1$ (small $e_1$)")
    ax.plot(e1, e1, ":", lw=1, color="grey", label=r"$e_1$")
    ax.set(xlabel=r"$e_1=\sqrt{B/A}$", ylabel=r"$\beta_0$", xlim=(0, 1), ylim=(0, 1.05))
    ax.legend()
    return fig


def _ellipse(b, beta, n=200):
    angle = np.linspace(0, 2 * np.pi, n)
    return b * np.cos(angle), b / beta * np.sin(angle)


@_styled
def growing_ellipse(model: ContactModel = cases.DEFAULT, load: PiecewiseLinearLoad = cases.STEP,
                    times=(0.0, 1.0, 3.0, 10.0)):
    """The zero-order contact ellipse ``contact_0`` at several times."""
    sol = zero_order.solve(model, load, times)
    fig = BookFigure(figsize=(5.5, 4.5), layout="constrained")
    ax = fig.subplots()
    for k, (t, b) in enumerate(zip(sol.t, sol.b, strict=True)):
        ax.plot(*_ellipse(b, sol.beta[0]), LINESTYLES[k % 4], label=f"$t={t:g}$, $b_0={b:.3f}$")
    ax.set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
    return fig


@_styled
def pressure_profiles(model: ContactModel = cases.DEFAULT, load: PiecewiseLinearLoad = cases.STEP,
                      times=(0.0, 1.0, 3.0, 10.0), n: int = 301, narrow: bool = False):
    """P^(0) along the x1 and x2 axes at several times (``P_0_fin1``, ``P_0_fin2``); ``narrow``: the panels stacked."""
    sol = zero_order.solve(model, load, times)
    b_max, beta = sol.b[-1], sol.beta[0]
    x1 = np.linspace(-1.05, 1.05, n) * b_max
    x2 = x1 / beta
    P1 = sol.pressure(x1, 0.0)
    P2 = sol.pressure(0.0, x2)
    fig, axes = _panels(narrow, (9.0, 3.8), (1, 2), sharey=True)
    for k, t in enumerate(sol.t):
        axes[0].plot(x1, P1[k], LINESTYLES[k % 4], label=f"$t={t:g}$")
        axes[1].plot(x2, P2[k], LINESTYLES[k % 4])
    axes[0].set(xlabel="$x_1$ ($x_2=0$)", ylabel=r"$P^{(0)}$")
    axes[1].set(xlabel="$x_2$ ($x_1=0$)")
    axes[0].legend()
    return fig


@_styled
def approach_and_semi_axis(model: ContactModel = cases.DEFAULT, loads=None, t_max: float = 10.0, n: int = 400,
                           narrow: bool = False):
    """delta0(t) (``delta_0``) and b0(t) (``b_0(t)``) for several load histories; ``narrow``: the panels stacked."""
    loads = {"step": cases.STEP, "ramp and hold": cases.RAMP} if loads is None else loads
    t = np.linspace(0.0, t_max, n)
    fig, axes = _panels(narrow, (9.0, 3.6), (1, 2))
    for k, (name, load) in enumerate(loads.items()):
        sol = zero_order.solve(model, load, t)
        axes[0].plot(t, sol.delta, LINESTYLES[k % 4], label=name)
        axes[1].plot(t, sol.b, LINESTYLES[k % 4], label=name)
    axes[0].set(xlabel="$t$", ylabel=r"$\delta^{(0)}(t)$")
    axes[1].set(xlabel="$t$", ylabel=r"$b_0(t)$")
    axes[0].legend()
    return fig


@_styled
def zero_order_explorer(e1: float = ZERO["e1"], chi: float = ZERO["chi"], load: str = ZERO["load"],
                        t: float = ZERO["t"], n: int = 121):
    """The explorer's view: the pressure map at time t with the ellipse, and both axial profiles.

    ``load`` is ``"step"`` (F = 1 from t = 0) or ``"ramp"`` (F = 1 reached at t = 2, then held):
    :data:`cartilage.site.sliders.LOADS`; mu that of the default case. Defaults: the sliders'.
    """
    if load not in sliders.LOADS:
        raise ValueError(f"load = {load!r} is not one of {list(sliders.LOADS)}")
    model = cases.default(e1=e1, chi=chi)
    sol = zero_order.solve(model, sliders.LOADS[load], [t])
    b, beta = sol.b[0], sol.beta[0]
    extent = 1.1 * max(b, b / beta, 1e-12)
    x = np.linspace(-extent, extent, n)
    X1, X2 = np.meshgrid(x, x)
    P = sol.pressure(X1, X2)[0]
    fig = BookFigure(figsize=(9.5, 4.0), layout="constrained")
    axes = fig.subplots(1, 2)
    image = axes[0].pcolormesh(X1, X2, P, shading="auto", cmap="viridis")
    axes[0].plot(*_ellipse(b, beta), "w--", lw=1)
    axes[0].set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal",
                title=f"$P^{{(0)}}$ at $t={t:g}$ ({load}), $e_1={e1:g}$, $\\chi={chi:g}$")
    fig.colorbar(image, ax=axes[0])
    axes[1].plot(x, sol.pressure(x, 0.0)[0], label="along $x_1$")
    axes[1].plot(x, sol.pressure(0.0, x)[0], label="along $x_2$")
    axes[1].set(xlabel="coordinate", ylabel=r"$P^{(0)}$",
                title=rf"$b_0={b:.3f}$, $\beta_0={beta:.3f}$, $\delta_0={sol.delta[0]:.3f}$")
    axes[1].legend()
    return fig


@_styled
def first_order_coefficients(model: ContactModel = cases.FIRST_ORDER,
                             load: PiecewiseLinearLoad = cases.STEP, t_max: float = 10.0, n: int = 501,
                             narrow: bool = False):
    """The shape of the first-order zone over time: eps a_ij b^4 (``Q1`` at the scale of the zone); the part of
    ``Q1`` that is not a multiple of (x1^2 + beta^2 x2^2)^2 = b^4 (1 - Q0)^2, which alone would change the zone's size
    but not its shape (a22 - 2 beta^2 a40 and a04 - beta^4 a40, at the same scale); and the estimated error of the
    first-order approach (``error_estimate``: the identity delta01 missed) with the book's warning level.
    ``narrow``: the panels stacked."""
    sol = first_order.solve(model, load, np.linspace(0.0, t_max, n))
    fig, axes = _panels(narrow, (9.5, 3.6), (1, 3))
    # a40 and a22 nearly coincide for this case: line style and marker tell them apart, and the middle panel
    # plots what makes them differ
    for k, (row, name) in enumerate(zip(model.eps * sol.A, ["a_{40}", "a_{22}", "a_{04}"], strict=True)):
        axes[0].plot(sol.t, row, LINESTYLES[k], marker=MARKERS[k], markevery=(8 * k, 25), ms=6, mfc="none",
                     label=rf"$\varepsilon\,{name}\,b_1^4$")
    axes[0].set(xlabel="$t$", ylabel="coefficient of $Q_1$ in $x/b_1$")
    axes[0].legend()
    # Q1 = c (x1^2 + beta^2 x2^2)^2 / b^4, a quartic of Q0 alone, would have a22 = 2 beta^2 a40, a04 = beta^4 a40
    a40, a22, a04 = model.eps * sol.A
    beta2 = sol.beta**2
    axes[1].plot(sol.t, a22 - 2 * beta2 * a40, LINESTYLES[1], color="C1",
                 label=r"$\varepsilon\,(a_{22} - 2\beta_1^2a_{40})\,b_1^4$")
    axes[1].plot(sol.t, a04 - beta2**2 * a40, LINESTYLES[2], color="C2",
                 label=r"$\varepsilon\,(a_{04} - \beta_1^4a_{40})\,b_1^4$")
    axes[1].axhline(0, color="grey", lw=0.5)
    axes[1].set(xlabel="$t$", ylabel="the part that changes the shape")
    axes[1].legend()
    estimate = 100 * sol.error_estimate
    warn = 100 * first_order.ACCURACY_WARN
    axes[2].plot(sol.t, estimate)
    axes[2].axhline(warn, color="grey", ls=":", lw=1)
    axes[2].annotate("above this line the book\ncalls it doubtful", (sol.t[-1], warn), xytext=(0, -4),
                     textcoords="offset points", ha="right", va="top", color="grey")
    axes[2].set(xlabel="$t$", ylabel="estimated error of the approach (%)",
                ylim=(0, max(1.2 * estimate.max(), 1.1 * warn)))
    return fig


def _radial_deviation(sol, z, k, phi):
    """r_1(phi) / r_0(phi) - 1 along physical rays: first-order boundary against the zero-order ellipse."""
    x1, x2 = sol.boundary(721)
    angle = np.unwrap(np.arctan2(x2[k], x1[k]))
    r1 = np.interp(phi, angle, np.hypot(x1[k], x2[k]))
    r0 = z.b[k] / np.sqrt(np.cos(phi) ** 2 + z.beta[k] ** 2 * np.sin(phi) ** 2)
    return r1 / r0 - 1.0


@_styled
def first_order_contours(model: ContactModel = cases.FIRST_ORDER,
                         load: PiecewiseLinearLoad = cases.STEP, times=(0.0, 1.0, 10.0), magnify: float = 30.0,
                         narrow: bool = False):
    """The first-order contour ``Q0 + eps Q1 = 0`` against the zero-order ellipse, and their radial difference.

    The two differ by a fraction of a per cent, invisible at true scale; the left panel draws the first-order contour
    with its radial departure from the ellipse multiplied by ``magnify`` (said in the title), the right panel the
    departure itself, in per cent, at true scale. ``narrow``: the panels stacked."""
    t = np.union1d(np.linspace(0.0, max(times), 401), times)
    sol = first_order.solve(model, load, t)
    z = zero_order.solve(ContactModel(model.e1, model.e2, model.mu, model.chi), load, t)
    fig, axes = _panels(narrow, (9.5, 4.2), (1, 2), panel_height=3.4)
    phi = np.linspace(0.0, np.pi / 2, 181)
    around = np.linspace(0.0, 2 * np.pi, 361)
    for i, time in enumerate(times):
        k = int(np.searchsorted(t, time))
        # the radial departure along physical rays, by symmetry from the first quadrant
        quarter = np.abs(np.arctan2(np.abs(np.sin(around)), np.abs(np.cos(around))))
        departure = _radial_deviation(sol, z, k, quarter)
        r0 = z.b[k] / np.sqrt(np.cos(around) ** 2 + z.beta[k] ** 2 * np.sin(around) ** 2)
        r = r0 * (1 + magnify * departure)
        (line,) = axes[0].plot(r * np.cos(around), r * np.sin(around), LINESTYLES[i % 4], label=f"$t={time:g}$")
        axes[0].plot(r0 * np.cos(around), r0 * np.sin(around), ls=":", lw=1, color=line.get_color())
        axes[1].plot(np.degrees(phi), 100 * _radial_deviation(sol, z, k, phi), LINESTYLES[i % 4],
                     color=line.get_color(), label=f"$t={time:g}$")
    axes[0].set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal",
                title=f"first order, departure ×{magnify:g} (dotted: zero order)")
    axes[0].legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
    axes[1].axhline(0, color="grey", lw=0.5)
    axes[1].set(xlabel=r"direction $\varphi$ from the $x_1$ axis (°)",
                ylabel=r"$r_1(\varphi)/r_0(\varphi) - 1$ (%)", xlim=(0, 90),
                title=rf"true scale, $\varepsilon={model.eps:g}$")
    return fig


@_styled
def eps_sensitivity(e1s=(0.3, 0.6, 1.0), e2s=(0.5, 1.0, 1.5), e1: float = 0.6, e2: float = 0.8, mu: float = 2.0,
                    chi: float = 1.0, load: PiecewiseLinearLoad = cases.STEP, eps=(-0.1, -0.05, 0.0, 0.05, 0.1),
                    times=(0.0, 10.0), narrow: bool = False):
    """Relative change of delta, b and beta against eps, first order over zero order.

    Top row: several e1 at e2 = ``e2``; bottom row: several e2 at e1 = ``e1`` (eps limited to |eps| <= 0.05
    there, where the larger e2 keeps the first-order zone a small perturbation). Solid: t = times[0]; dashed:
    t = times[1]. ``narrow``: the six panels stacked, the e1 family's three above the e2 family's.
    """
    from matplotlib.lines import Line2D

    t = np.linspace(0.0, max(times), 201)
    fig = BookFigure(figsize=(NARROW_WIDTH, 15.0) if narrow else (9.5, 6.6), layout="constrained")
    subfigs = fig.subfigures(2, 1)
    axes = np.array([sub.subplots(3, 1, sharex=True) if narrow else sub.subplots(1, 3, sharex=True)
                     for sub in subfigs])
    rows = [[(e, e2) for e in e1s], [(e1, e) for e in e2s]]
    eps_rows = [np.array(eps), np.array([e for e in eps if abs(e) <= 0.05])]
    labels = [lambda a, b: f"$e_1={a:g}$", lambda a, b: f"$e_2={b:g}$"]
    for row, (pairs, eps_values, label) in enumerate(zip(rows, eps_rows, labels, strict=True)):
        for i, (a, b) in enumerate(pairs):
            z = zero_order.solve(ContactModel(a, b, mu, chi), load, t)
            sols = [first_order.solve(ContactModel(a, b, mu, chi, float(e)), load, t) for e in eps_values]
            for time, style in zip(times, ["-", "--"], strict=True):
                k = int(np.searchsorted(t, time))
                for ax, name in zip(axes[row], ["delta", "b", "beta"], strict=True):
                    change = [100 * (getattr(s, name)[k] / getattr(z, name)[k] - 1) for s in sols]
                    ax.plot(eps_values, change, style, marker=MARKERS[i], ms=5, color=f"C{i}")
        for ax, name in zip(axes[row], [r"\delta", "b", r"\beta"], strict=True):
            ax.set(xlabel=r"$\varepsilon$", ylabel=rf"${name}^{{(1)}}/{name}^{{(0)}} - 1$ (%)")
            ax.set_xticks(eps_values, labels=[f"{e:g}" for e in eps_values])
        handles = [Line2D([], [], color=f"C{i}", marker=MARKERS[i], label=label(a, b))
                   for i, (a, b) in enumerate(pairs)]
        handles += [Line2D([], [], color="grey", ls=style, label=f"$t={time:g}$")
                    for time, style in zip(times, ["-", "--"], strict=True)]
        subfigs[row].legend(handles=handles, loc="outside lower center" if narrow else "outside right center",
                            ncols=3 if narrow else 1)
    return fig


@_styled
def first_order_explorer(eps: float = FIRST["eps"], e1: float = FIRST["e1"], e2: float = FIRST["e2"],
                         t: float = FIRST["t"], n: int = 301):
    """The first-order explorer's view at time t under the book's step load: contour against the ellipse,
    pressure along both axes at first and zero order; mu and chi those of the default case. Defaults: the
    sliders'."""
    grid = np.union1d(np.linspace(0.0, t, n), [t])
    sol = first_order.solve(cases.default(e1=e1, e2=e2, eps=eps), cases.STEP, grid)
    z = zero_order.solve(cases.default(e1=e1, e2=e2), cases.STEP, [t])
    k = grid.size - 1
    fig = BookFigure(figsize=(9.5, 4.0), layout="constrained")
    axes = fig.subplots(1, 2)
    x1, x2 = sol.boundary(241)
    axes[0].plot(x1[k], x2[k], label="first order")
    axes[0].plot(*_ellipse(z.b[0], z.beta[0]), "--", label="zero order")
    axes[0].set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal",
                title=rf"$t={t:g}$, $\varepsilon={eps:g}$, $e_1={e1:g}$, $e_2={e2:g}$")
    axes[0].legend(loc="upper right")
    extent = 1.05 * max(z.b[0], z.b[0] / z.beta[0])
    x = np.linspace(-extent, extent, 241)
    axes[1].plot(x, sol.pressure(x, 0.0, t=[grid[k]])[0], color="C0", label="first order, along $x_1$")
    axes[1].plot(x, sol.pressure(0.0, x, t=[grid[k]])[0], color="C1", label="first order, along $x_2$")
    axes[1].plot(x, z.pressure(x, 0.0)[0], ":", color="C0", label="zero order")
    axes[1].plot(x, z.pressure(0.0, x)[0], ":", color="C1")
    axes[1].set(xlabel="coordinate", ylabel="pressure",
                title=rf"$\delta^{{(1)}}={sol.delta[k]:.4f}$, $\delta^{{(0)}}={z.delta[0]:.4f}$")
    axes[1].legend(fontsize=11)
    return fig


@_styled
def asymptotic_errors(data, quantity: str = "delta", early: int = 1, late: int = -1, narrow: bool = False):
    """Errors of the zero-order (dashed) and first-order (solid) approximations against eps, one panel per
    gap shape, from the stored verification runs (:mod:`cartilage.studies.verification`); ``narrow``: the panels
    stacked."""
    t = data["t"]
    fig, axes = _panels(narrow, (9.5, 4.4), (1, len(verification.CASES)), sharey=True, panel_height=2.8)
    series = [("step", early, "C0"), ("step", late, "C1"), ("ramp", late, "C2")]
    for ax, case in zip(axes, verification.CASES, strict=True):
        shown = []  # every error drawn in this panel, for placing the slope guides below them
        for load, k, color in series:
            eps, e0, e1 = verification.errors(data, case, load, quantity, k)
            if e0.max() < 1e-12:  # the quantity does not change with eps (symmetry): nothing to measure
                continue
            if np.all(e0 > 0):
                ax.loglog(eps, e0, "--", color=color, marker="o", ms=5, mfc="none")
                shown.append(e0)
            if np.all(e1 > 0):
                ax.loglog(eps, e1, "-", color=color, marker="s", ms=5)
                shown.append(e1)
        if not shown:
            ax.text(0.5, 0.5, "no $\\varepsilon$-effect\n(symmetry)", transform=ax.transAxes, ha="center")
        ref = np.array([eps[0], eps[-1]])
        if shown:
            # the guides run a factor 3 below the lowest error of the panel, so that they never hide data
            low = np.min(shown, axis=0)
            ax.loglog(ref, np.min(low / eps) / 3 * ref, ":", color="grey", lw=1.2)
            ax.loglog(ref, np.min(low / eps**2) / 3 * ref**2, "-.", color="grey", lw=1.2)
        title = re.sub(r"e(\d)=([\d.]+)", r"$e_\1=\2$", case)  # "e1=0.6, e2=0.8" -> "$e_1=0.6$, $e_2=0.8$"
        ax.set(title=title, xlabel=r"$\varepsilon$", xscale="log", xlim=(eps[0] / 1.2, eps[-1] * 1.2))
        ax.set_xticks(eps, labels=[f"{e:g}" for e in eps])
        ax.minorticks_off()
    _ylabel(fig, axes, f"relative error of {quantity}", narrow)
    handles = [Line2D([], [], color=color, lw=6, label=f"{load}, $t={t[k]:g}$") for load, k, color in series]
    handles += [Line2D([], [], color="black", ls="-", marker="s", label="first order"),
                Line2D([], [], color="black", ls="--", marker="o", mfc="none", label="zero order"),
                Line2D([], [], color="grey", ls=":", lw=1.2, label="slope 1"),
                Line2D([], [], color="grey", ls="-.", lw=1.2, label="slope 2")]
    fig.legend(handles=handles, loc="outside lower center", ncols=2 if narrow else 7, handlelength=2.2,
               columnspacing=1.0)
    return fig


@_styled
def theta_effect(model: ContactModel = cases.FIRST_ORDER, load: PiecewiseLinearLoad = cases.STEP,
                 t_max: float = 4.0, steps: int = 40, nodes: int = 40):
    """The eps-increment of the pressure along the x1 axis at t_max: numerical reference against first order.

    ``P(eps) - P(0)`` from the reference on one grid, and ``P^(1) - P^(0)`` from the asymptotics; the rim
    that entered the zone after t = 0 is where the theta approximation acts.
    """
    t = np.linspace(0.0, t_max, steps + 1)
    ref = reference.solve(model, load, t, nodes=nodes)
    ref0 = reference.solve(ContactModel(model.e1, model.e2, model.mu, model.chi), load, t, grid=ref.grid)
    f = first_order.solve(model, load, np.linspace(0.0, t_max, 10 * steps + 1))
    z = zero_order.solve(ContactModel(model.e1, model.e2, model.mu, model.chi), load, t)
    x1 = ref.grid.x1
    fig = BookFigure(figsize=(6.5, 3.8), layout="constrained")
    ax = fig.subplots()
    ax.plot(x1, (ref.P[-1, :, 0] - ref0.P[-1, :, 0]) / model.eps, "k.", ms=4, label="numerical reference")
    asym = (f.pressure(x1, 0.0, t=[t_max])[0] - z.pressure(x1, 0.0)[-1]) / model.eps
    ax.plot(x1, asym, "-", label="first order")
    ax.axvline(float(z.b[0]), color="grey", ls=":", lw=1)
    ax.text(float(z.b[0]), 0.96, " edge of the zone at t = 0", va="top", transform=ax.get_xaxis_transform())
    ax.set(xlabel="$x_1$ ($x_2 = 0$)", ylabel=r"$[P(\varepsilon) - P(0)] / \varepsilon$",
           title=rf"$t={t_max:g}$, $\varepsilon={model.eps:g}$, $e_1={model.e1:g}$, $e_2={model.e2:g}$")
    ax.legend(loc="lower left")
    return fig


# --------------------------------------------------------------------------- formulation (Section 2)

@_styled
def gap_readings(R: float = 1.0, strain: float = 0.15, n: int = 201):
    """Three readings of a tangential surface displacement on a curved bone (``pert_surfaces``, ``EqForPhi``).

    The undeformed surface z = -x^2/(2R) of bone 1 and an outward displacement u = strain * x (exaggerated),
    with no normal displacement: as printed, z = -Phi(x + u); for a horizontal u the point above x came from
    x - u, z = -Phi(x - u); for u along the surface (a thin layer on a curved bone) the surface is unchanged.
    """
    x = np.linspace(-0.6, 0.6, n) * R
    Phi = lambda y: y * y / (2 * R)  # noqa: E731
    u = strain * x
    X = x / (1 + strain)  # the horizontal reading exactly: X + strain X = x
    fig = BookFigure(figsize=(6.5, 3.8), layout="constrained")
    ax = fig.subplots()
    ax.plot(x, -Phi(x), color="black", lw=2, label="undeformed; also $u$ along the surface")
    ax.plot(x, -Phi(x + u), "--", color="C3", label=r"printed: $z=-\Phi(x+u)$")
    ax.plot(x, -Phi(X), "-.", color="C0", label=r"horizontal $u$: $z=-\Phi(x-u)$")
    for x0 in (-0.4 * R, 0.4 * R):
        ax.annotate("", xy=(x0 * (1 + strain), -Phi(x0)), xytext=(x0, -Phi(x0)),
                    arrowprops=dict(arrowstyle="->", color="C0"))
    ax.set(xlabel="$x$", ylabel="$z$", title=rf"an outward displacement $u = {strain:g}\,x$ of the surface of bone 1")
    ax.legend(loc="lower center")
    return fig


@_styled
def preset_contacts(data=None, narrow: bool = False):
    """The zero-order contact ellipse of each joint preset in millimetres, standing (solid, after 600 s) and
    walking (dashed, at the peak), from the stored runs. ``narrow``: the legend below the ellipses."""
    data = presets.load()["presets"] if data is None else data
    fig = BookFigure(figsize=(NARROW_WIDTH, 5.6) if narrow else (8.0, 4.2), layout="constrained")
    ax = fig.subplots()
    angle = np.linspace(0, 2 * np.pi, 200)
    joints = sorted({name.split(",")[0] for name in data}, key=list(dict.fromkeys(n.split(",")[0] for n in data)).index)
    for i, joint in enumerate(joints):
        for activity, style in (("standing", "-"), ("walking", "--")):
            run = data[f"{joint}, {activity}"]
            a1, a2 = np.array(run["orders"]["0"]["semi_axes"][-1]) * 1e3
            ax.plot(a1 * np.cos(angle), a2 * np.sin(angle), style, color=f"C{i}",
                    label=joint if activity == "standing" else None)
    ax.set(aspect="equal", xlabel="$x_1$ (mm), the more curved direction", ylabel="$x_2$ (mm)")
    if narrow:
        fig.legend(loc="outside lower center", ncols=2, title="solid: standing, dashed: walking")
    else:
        ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), title="solid: standing\ndashed: walking")
    return fig


@_styled
def preset_effects(data=None):
    """What the paper's tangential term would change in each preset, in each of its readings with a term
    (``presets.READINGS``): the numerical reference of the paper's model against zero order, in per cent, for the
    approach, the peak pressure and the contact area (one panel each, stacked, so that the figure keeps its size on a
    narrow screen), at the last reported time, from the stored runs. Zero order is the supported reading, "none"
    (the tangential chapter): no bar."""
    data = presets.load()["presets"] if data is None else data
    names = list(data)
    quantities = [("approach", "approach $\\delta_*$"), ("peak_pressure", "peak pressure"), ("area", "contact area")]
    changes = {r: presets.tangential_changes(data, reading=r) for r in presets.READINGS}
    fig = BookFigure(figsize=(6.5, 8.4), layout="constrained")
    axes = fig.subplots(len(quantities), 1, sharex=True)
    width = 0.8 / len(presets.READINGS)
    x = np.arange(len(names))
    for ax, (key, label) in zip(axes, quantities, strict=True):
        for i, reading in enumerate(presets.READINGS):
            change = [np.nan if changes[reading][n] is None else changes[reading][n][key] for n in names]
            ax.bar(x + (i - (len(presets.READINGS) - 1) / 2) * width, change, width, label=reading, color=f"C{i}",
                   hatch=["", "//", ".."][i], edgecolor="black", linewidth=0.5)
        ax.axhline(0, color="black", lw=0.8)
        ax.set(ylabel=f"{label} (%)")
    axes[-1].set_xticks(x, [n.replace(", ", "\n") for n in names])
    axes[0].legend(title="reading of the paper's term", ncols=3, loc="lower center", bbox_to_anchor=(0.5, 1.0))
    return fig


@_styled
def physical_explorer(**values):
    """The physical explorer's view at slider values in the sliders' units (:mod:`cartilage.site.sliders`: thicknesses
    in mm, shear moduli in MPa, permeabilities in 1e-15 m^4/(N s), radii in mm, R_j^(n) along direction j of bone
    n, a held load F in N, a time t in s; those not given at their defaults, the knee standing). Left: the
    zero-order contact ellipse in mm at t = 0 and at t; right: the dimensionless groups and the limits of the
    model that the view exceeds."""
    v = sliders.defaults("physical") | values
    si = {k: x * sliders.PHYSICAL_UNITS[k] for k, x in v.items()}
    layers = tuple(physical.Layer(thickness=si[f"h{n}"], shear_modulus=si[f"mu{n}"], permeability=si[f"k{n}"])
                   for n in (1, 2))
    joint = physical.Joint(layers=layers, radii=((si["R11"], si["R21"]), (si["R12"], si["R22"])))
    load = StepLoad(si["F"])
    t = si["t"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", physical.ValidityWarning)  # the view lists the limits it exceeds itself
        res = physical.solve(joint, load, [0.0, t], order=0)
    g = presets.groups(joint, load)
    fig = BookFigure(figsize=(9.5, 4.0), layout="constrained")
    ax, text = fig.subplots(1, 2, width_ratios=[1.4, 1])
    angle = np.linspace(0, 2 * np.pi, 200)
    for k, style in ((0, "--"), (1, "-")):
        a1, a2 = res.semi_axes[k] * 1e3
        ax.plot(a1 * np.cos(angle), a2 * np.sin(angle), style, label=f"$t={res.t[k]:g}$ s")
    first, second = ("second", "first") if joint.swapped else ("first", "second")
    ax.set(aspect="equal", xlabel=f"$x_1$ (mm), the joint's {first} direction",
           ylabel=f"$x_2$ (mm), {second} direction")
    ax.legend(loc="upper right")
    e2 = "n/a" if g["e2"] is None else f"{g['e2']:.3f}"
    lines = [f"$e_1 = {g['e1']:.3f}$,   $e_2 = $ {e2}",
             rf"$\mu = Am = {g['mu']:.3g}$ Pa/m$^4$",
             rf"$\chi = {g['chi']:.3g}$ 1/s (creep time {g['creep_time']:.0f} s)",
             (rf"$\hat\varepsilon = {g['eps_hat']:.3f}$" if g["e2"] is not None
              else r"$\hat\varepsilon$: n/a ($\tilde B/\tilde A \leq 0$: not of the paper's form)"),
             rf"strain $\delta_*/(h_1+h_2)$: {res.strain[0]:.3f} at $t=0$, {res.strain[1]:.3f} at $t$",
             f"peak pressure {res.peak_pressure[0] / 1e6:.2f} MPa at $t=0$",
             rf"approach $\delta_* = {res.approach[0] * 1e6:.0f}$ $\mu$m at $t=0$",
             rf"$h/b$: {max(g['thickness']) / res.semi_axes[0, 0]:.3f}"]
    lines += (["outside the model's limits:"] + [f"  {f.name.replace('_', ' ')} {f.value:.2g} > {f.limit:g}"
                                                 for f in res.validity] if res.validity
              else ["inside the model's limits"])
    text.axis("off")
    text.text(0.0, 1.0, "\n".join(lines), va="top", fontsize="medium", transform=text.transAxes)
    return fig


# --------------------------------------------------------------------------- identities (Section 3)

@_styled
def identity_convergence(model: ContactModel = cases.IDENTITIES,
                         load: PiecewiseLinearLoad = cases.STEP, t_max: float = 2.0, steps: int = 10,
                         nodes=(20, 40, 80), runs=None):
    """|residual| of each identity of Section 3 on the numerical reference against the grid (nodes per semi-axis),
    at t_max; the identity ``rel1`` with the printed ``Psi_j`` for comparison, and a slope-2 guide. ``runs``: the
    reference solutions for ``nodes`` if already computed (they are recomputed otherwise)."""
    t = np.linspace(0.0, t_max, steps + 1)
    runs = [reference.solve(model, load, t, nodes=n) for n in nodes] if runs is None else list(runs)
    res = [identities.residuals(r) for r in runs]
    printed = [identities.residuals(r, psi_j="printed")["rel1"][-1] for r in runs]
    fig = BookFigure(figsize=(6.5, 4.5), layout="constrained")
    ax = fig.subplots()
    # rel2a with N = 0 is rel1 itself: one curve for both
    shown = {"delta01": "delta01", "rel1": "rel1 (= rel2a, N = 0)", "rel2a_N1": "rel2a, N = 1",
             "rel2a_N2": "rel2a, N = 2"}
    for (name, label), style in zip(shown.items(), ["o-", "s-", "v-.", "d:"], strict=True):
        ax.loglog(nodes, [abs(r[name][-1]) for r in res], style, label=label, ms=5)
    ax.loglog(nodes, np.abs(printed), "x-", color="black", label="rel1 with the printed Psi_j")
    guide = np.array([nodes[0], nodes[-1]], dtype=float)
    ax.loglog(guide, 0.5 * abs(res[0]["delta01"][-1]) * (guide / guide[0]) ** -2, ":", color="grey",
              label="slope $-2$")
    ax.set(xlabel="grid nodes per semi-axis", ylabel="|relative residual|",
           title=rf"numerical reference, $\varepsilon={model.eps:g}$, $t={t_max:g}$")
    ax.set_xticks(nodes, labels=[str(n) for n in nodes])
    ax.minorticks_off()
    ax.legend(loc="lower left")
    return fig


# --------------------------------------------------------------------------- thin layers (the peer)

@_styled
def thin_layer_errors(rows=None, e1s=(0.5, 0.7, 1.0), joints=None, narrow: bool = False):
    """The thin-layer model's error at equal approach against ContactMechanics (three-dimensional, incompressible,
    bonded layer): |ratio - 1| for the force, the contact area and the peak pressure against h/b, log-log, with the
    leading power law C (h/b)^p fitted (with a first correction) on the four smallest h/b (dashed), and the joint
    presets' h/b marked (dotted). From the stored comparison. ``narrow``: the panels stacked."""
    rows = thin_layer.load()[0] if rows is None else rows
    joints = presets.thickness_ratios() if joints is None else joints
    fig, axes = _panels(narrow, (9.5, 3.8), (1, 3), sharey=True, panel_height=2.8)
    labels = {"force_ratio": "force: $F_{3D}/F_{thin} - 1$", "area_ratio": "area: $1 - A_{3D}/A_{thin}$",
              "peak_ratio": "peak: $p_{3D}/p_{thin} - 1$"}
    for ax, (q, title) in zip(axes, labels.items(), strict=True):
        for i, e1 in enumerate(e1s):
            sel = sorted((r for r in rows if r["e1"] == e1), key=lambda r: r["h_over_b"])
            x = np.array([r["h_over_b"] for r in sel])
            y = np.abs(np.array([r[q] for r in sel]) - 1)
            p, C, d = thin_layer.fit_power_law(x, [r[q] for r in sel])
            ax.loglog(x, y, ["o", "s", "^"][i], color=f"C{i}", ms=4, label=f"$e_1={e1:g}$")
            xs = np.geomspace(x.min(), x.max(), 50)
            ax.loglog(xs, C * xs**p, "--", color=f"C{i}", lw=0.8)  # the leading power law of the fit
        for name, hb in joints.items():
            if "standing" in name:
                ax.axvline(hb, color="grey", lw=0.6, ls=":")
        ax.set(xlabel="$h/b$", title=title)
    _ylabel(fig, axes, "relative error of the thin-layer model", narrow)
    handles = [Line2D([], [], ls="none", marker=["o", "s", "^"][i], color=f"C{i}", ms=5, label=f"$e_1={e1:g}$")
               for i, e1 in enumerate(e1s)]
    handles += [Line2D([], [], ls="--", color="black", lw=0.8, label="fitted power law"),
                Line2D([], [], ls=":", color="grey", lw=0.8, label="joint presets (standing)")]
    fig.legend(handles=handles, loc="outside lower center", ncols=2 if narrow else 5)
    # preset names at the bottom of the last panel, staggered in height so that neighbours do not overlap
    ymin = axes[0].get_ylim()[0]
    standing = sorted((hb, name.split(",")[0]) for name, hb in joints.items() if "standing" in name)
    for j, (hb, name) in enumerate(standing):
        axes[2].text(hb, ymin * (1.5 if j % 2 == 0 else 12.0), " " + name, rotation=90, fontsize=11, color="dimgrey",
                     va="bottom")
    return fig


_MODEL_STYLE = {"linear": ("s", "C0", "(L) vertical gap"), "linear-exact-gap": ("^", "C1", "(LG) exact gap"),
                "neo-hookean": ("o", "C2", "(N) neo-Hookean"), "mooney-rivlin": ("D", "C3", "(N') Mooney-Rivlin")}
_VARIANT_STYLE = {"with traction": ("-", "C1"), "consistent": ("--", "black"), "as printed": ("-.", "C5"),
                  "horizontal": (":", "C4"), "none": ("-", "grey")}


@_styled
def tangential_changes(rows=None, h_over_a: float = 0.1, narrow: bool = False):
    """The change of the approach at equal force from the paper's kinematics without the tangential term (L0),
    over the mean strain, against the strain, for cases S and P: the finite-element formulations (markers; the
    h/a of the title filled, the others open) and each kinematic variant's first-order prediction (lines). From
    the stored finite-element runs. ``narrow``: the panels stacked."""
    rows = finite_strain.load()[0] if rows is None else rows
    fig, axes = _panels(narrow, (9.5, 4.2), (1, 2), sharey=True, panel_height=3.4)
    for ax, case in zip(axes, finite_strain.CASES, strict=True):
        for model, (marker, colour, label) in _MODEL_STYLE.items():
            entries = finite_strain.changes(rows, model)
            for hoa in finite_strain.H_OVER_A:
                sel = sorted((e for e in entries if e["case"] == case and e["h_over_a"] == hoa),
                             key=lambda e: e["strain"])
                x = np.array([e["strain"] for e in sel])
                y = np.array([e["approach"] for e in sel]) / x
                filled = hoa == h_over_a
                ax.semilogx(x, y, marker=marker, color=colour, ls="-" if filled else "none", lw=0.8, ms=6,
                            mfc=colour if filled else "none", label=label if filled else None)
        strains = np.geomspace(min(finite_strain.STRAINS), max(finite_strain.STRAINS), 20)
        for variant, (ls, colour) in _VARIANT_STYLE.items():
            y = [finite_strain.predicted_change(case, variant, h_over_a, s)["approach"] / s for s in strains]
            ax.semilogx(strains, y, ls=ls, color=colour, lw=1.4)
        ax.axhline(0.0, color="lightgrey", lw=0.6, zorder=0)
        ax.set(xlabel="mean strain $\\delta / h$", title=f"case {case}:\n{finite_strain.CASES[case]['title']}")
    _ylabel(fig, axes, "change of approach at equal force / strain", narrow)
    handles = [Line2D([], [], ls="none", marker=m, color=c, ms=6, label=lab) for m, c, lab in _MODEL_STYLE.values()]
    handles += [Line2D([], [], ls=ls, color=c, lw=1.4, label=f"predicted: {v}") for v, (ls, c) in
                _VARIANT_STYLE.items()]
    fig.legend(handles=handles, loc="outside lower center", ncols=2 if narrow else 3)
    return fig


@_styled
def surface_kinematics(result=None, strain: float = 0.01, model: str = "linear", narrow: bool = False):
    """The finite-element surface displacement in the zone (h/a = 0.1) against the thin-layer relation ``EqForU``
    applied to the finite-element pressure, ``-(h^2 / 2G) dp/ds``: the component along the surface and the
    horizontal one, over the approach, for cases S and P. From the stored finite-element runs. ``narrow``: the
    panels stacked."""
    result = finite_strain.load()[1] if result is None else result
    fig, axes = _panels(narrow, (9.5, 3.8), (1, 2), sharey=True, panel_height=3.2)
    for ax, case in zip(axes, finite_strain.CASES, strict=True):
        surface = next(s for s in result["surfaces"] if s["case"] == case and s["strain"] == strain
                       and s["model"] == model)
        view = finite_strain.surface_view(surface, case, strain)
        ax.plot(view["s_over_a"], view["along"], color="C0", label="FE: along the surface")
        ax.plot(view["s_over_a"], view["horizontal"], "--", color="C2", label="FE: horizontal")
        ax.plot(view["s_over_a"], view["predicted"], ":", color="black", lw=2.2,
                label="EqForU on the FE pressure")
        ax.set(xlabel="arc length / thin-layer radius $s/a$", title=f"case {case}, strain {strain:g}, {model}",
               xlim=(0, 1.2))
    _ylabel(fig, axes, "tangential displacement / approach", narrow)
    axes[0].legend(loc="upper left")
    return fig


@_styled
def problem_schematic(R1: float = 3.0, R2: float = 5.0, h1: float = 0.35, h2: float = 0.25, approach: float = 0.2):
    """The problem of Section 2 in one meridian section (not to scale): two convex bones (``surfaces``; radii R1
    and R2 in units of the zone), each with its bonded cartilage layer of thickness h_n; the undeformed gap
    Phi(x1) between the layers' surfaces (``Phi_Eq``); the approach delta_* by which bone 2 has moved towards
    bone 1; the contact zone omega, where the two layers are pressed to a common surface (drawn halfway between
    their undeformed positions); and the axes x1, z. Drawn from the parameters; nothing is computed. 6.5 inches
    wide with 12-point labels, so that a phone's column shows them 9 px high."""
    fig = BookFigure(figsize=(6.5, 4.0), layout="constrained")
    ax = fig.subplots()
    x = np.linspace(-2.4, 2.4, 481)
    s1 = -(x**2) / (2 * R1)  # layer 1's surface before loading, touching z = 0 at the apex
    s2 = x**2 / (2 * R2) - approach  # layer 2's surface before loading, moved down by the approach
    overlap = s2 < s1
    common = 0.5 * (s1 + s2)  # the deformed surfaces meet in the zone (schematic)
    top1 = np.where(overlap, common, s1)
    bottom2 = np.where(overlap, common, s2)
    ax.fill_between(x, s1 - h1 - 0.45, s1 - h1, color="#d9c7a7", lw=0)
    ax.fill_between(x, s1 - h1, top1, color="#9ecae1", lw=0)
    ax.fill_between(x, bottom2, s2 + h2, color="#c6dbef", lw=0)
    ax.fill_between(x, s2 + h2, s2 + h2 + 0.45, color="#e8dcc4", lw=0)
    ax.plot(x, s1, color="C0", lw=1.0, ls="--")
    ax.plot(x, x**2 / (2 * R2), color="C0", lw=1.0, ls=":")
    for text, (xt, zt) in {"bone 1": (-1.75, -1.05), "layer 1": (-1.0, -0.45), "layer 2": (-1.95, 0.3),
                           "bone 2": (-1.7, 0.78)}.items():
        ax.text(xt, zt, text, fontsize=12, ha="center", va="center")
    a = float(np.sqrt(approach / (1 / (2 * R1) + 1 / (2 * R2))))
    zc = float(common[len(x) // 2])
    ax.plot([-a, a], [zc, zc], color="C3", lw=3, solid_capstyle="butt")
    ax.annotate("contact zone $\\omega$", (-0.6 * a, zc), xytext=(-0.55, -0.95), color="C3", fontsize=12,
                ha="center", va="center", arrowprops={"arrowstyle": "-", "color": "C3", "lw": 0.8},
                bbox={"facecolor": "#d9c7a7", "edgecolor": "none", "pad": 1.0})
    xg = 1.95
    ax.annotate("", (xg, xg**2 / (2 * R2)), (xg, -(xg**2) / (2 * R1)),
                arrowprops={"arrowstyle": "<->", "color": "black", "lw": 1.0, "shrinkA": 0, "shrinkB": 0})
    ax.text(xg + 0.07, -0.33, "gap $\\Phi(x_1)$\nbefore loading", fontsize=12, va="center")
    ax.annotate("", (-0.25, -approach), (-0.25, 0.0),
                arrowprops={"arrowstyle": "->", "color": "black", "lw": 1.0, "shrinkA": 0, "shrinkB": 0})
    ax.text(-0.32, 0.1, "approach $\\delta_*$", fontsize=12, ha="right")
    for xh, top, h, name, colour in ((1.35, -(1.35**2) / (2 * R1), -h1, "h_1", "C0"),
                                     (1.0, 1.0**2 / (2 * R2) - approach, h2, "h_2", "#3b6ea5")):
        ax.annotate("", (xh, top + h), (xh, top),
                    arrowprops={"arrowstyle": "<->", "color": colour, "lw": 0.9, "shrinkA": 0, "shrinkB": 0})
        ax.text(xh + 0.06, top + h / 2, f"${name}$", color=colour, fontsize=12, va="center")
    ax.annotate("", (2.35, 0.0), (-2.35, 0.0), arrowprops={"arrowstyle": "->", "color": "grey", "lw": 0.8})
    ax.text(2.3, 0.06, "$x_1$", color="grey", fontsize=12, ha="right", va="bottom")
    ax.annotate("", (0.0, 1.0), (0.0, -1.2), arrowprops={"arrowstyle": "->", "color": "grey", "lw": 0.8})
    ax.text(0.06, 0.92, "$z$", color="grey", fontsize=12)
    ax.set(xlim=(-2.4, 3.25), ylim=(-1.4, 1.05), aspect="equal")
    ax.axis("off")
    fig.text(0.5, 0.01, "dashed, dotted: the layers' surfaces before loading,\ntouching at the origin; not to scale",
             ha="center", fontsize=11, color="dimgrey")
    return fig


@_styled
def finite_strain_verification(rows=None, peer_rows=None):
    """The finite-element peer's linear formulation L0 against the thin-layer closed form and against the
    ContactMechanics layer of the thin-layer chapter: |F/F_thin - 1| at equal approach against h/a, log-log, for
    cases S and P (1 % strain), with the stored ContactMechanics ratios of the same problem as case P (e1 = 1), and
    the slope 2 of the thin-layer error. From the stored runs."""
    rows = finite_strain.load()[0] if rows is None else rows
    peer_rows = thin_layer.load()[0] if peer_rows is None else peer_rows
    fig = BookFigure(figsize=(6.5, 4.2), layout="constrained")
    ax = fig.subplots()
    strain = min(finite_strain.STRAINS)
    for i, case in enumerate(finite_strain.CASES):
        sel = sorted((r for r in rows if r["case"] == case and r["model"] == finite_strain.BASELINE
                      and r["strain"] == strain), key=lambda r: r["h_over_a"])
        x = np.array([r["h_over_a"] for r in sel])
        ax.loglog(x, np.abs(np.array([r["force_ratio_thin"] for r in sel]) - 1), MARKERS[i], color=f"C{i}", ms=7,
                  ls="-", lw=0.8, label=f"FE peer, case {case} (L0)")
    peer = sorted((r for r in peer_rows if r["e1"] == 1.0 and 0.01 <= r["h_over_b"] <= 0.3),
                  key=lambda r: r["h_over_b"])
    xp = np.array([r["h_over_b"] for r in peer])
    ax.loglog(xp, np.abs(np.array([r["force_ratio"] for r in peer]) - 1), "x", color="black", ms=6,
              label="ContactMechanics (thin-layer chapter), $e_1 = 1$")
    xs = np.geomspace(0.01, 0.3, 20)
    ax.loglog(xs, 16 * xs**2, ":", color="grey", label="slope 2")
    ax.set(xlabel="thickness over thin-layer contact radius $h/a$", ylabel="$|F/F_{thin} - 1|$ at equal approach")
    ax.legend(loc="upper left")
    return fig


@_styled
def tangential_schematic(R: float = 2.5, h: float = 0.45, w0: float = 0.22, u0: float = 0.45, x0: float = 1.0):
    """What a tangential displacement does to the gap (not to scale): a layer on a convex bone, thinned in the zone
    by w (largest on the axis), its surface points slid outwards along the surface by u. The surface above a
    spatial point x is the one whose material came from X = x - u: it is lowered by w(x - u), not w(x), and the
    difference, -u w', is the consistent tangential term (``symbolic.formulation.consistent_gap``)."""
    fig = BookFigure(figsize=(6.5, 4.4), layout="constrained")
    ax = fig.subplots()
    x = np.linspace(-2.4, 2.4, 481)
    surface = -(x**2) / (2 * R)

    def thinning(s):
        return w0 * np.clip(1 - (s / 1.6) ** 2, 0, None) ** 2

    def slide(s):  # outward, zero on the axis and beyond the zone
        return u0 * np.sin(np.pi * np.clip(s / 1.6, -1, 1))

    deformed = surface - thinning(x - slide(x))
    ax.fill_between(x, surface - h - 0.35, surface - h, color="#d9c7a7", lw=0)
    ax.fill_between(x, surface - h, deformed, color="#9ecae1", lw=0)
    ax.plot(x, surface, color="C0", ls="--", lw=1.0)
    ax.plot(x, deformed, color="C3", lw=1.4)
    X = float(brentq(lambda s: s + slide(s) - x0, 0.0, x0))  # the material point that ends above x0
    zX, zx = -(X**2) / (2 * R), -(x0**2) / (2 * R)
    ax.plot([X], [zX], "o", color="black", ms=5)
    ax.annotate("", (x0, zx), (X, zX), arrowprops={"arrowstyle": "->", "color": "C2", "lw": 1.4,
                                                   "shrinkA": 3, "shrinkB": 0})
    ax.text(X - 0.1, zX + 0.16, "material point $X = x - u$", ha="right", fontsize=12)
    ax.text(x0 + 0.12, zx + 0.12, "slides by $u$\nalong the surface", color="C2", fontsize=12)
    ax.annotate("", (x0, zx - float(thinning(X))), (x0, zx),
                arrowprops={"arrowstyle": "->", "color": "C3", "lw": 1.2, "shrinkA": 0, "shrinkB": 0})
    ax.text(x0 - 0.08, zx - float(thinning(X)) - 0.04, "thinned by $w(x - u)$", color="C3", fontsize=12,
            ha="right", va="top")
    ax.plot([x0, x0], [zx + 0.05, 0.45], color="grey", lw=0.6, ls=":")
    ax.text(x0, 0.5, "spatial point $x$", color="grey", ha="center", fontsize=12)
    ax.text(-1.75, -0.84, "layer", fontsize=12, ha="center", va="center")
    ax.text(-1.9, -1.38, "bone", fontsize=12, ha="center", va="center")
    ax.set(xlim=(-2.4, 2.6), ylim=(-1.75, 0.65), aspect="equal")
    ax.axis("off")
    fig.text(0.5, 0.01, "dashed: the surface before loading; red: after it thinned and slid\n"
             "(not to scale). Above x the surface is lowered by w(x − u) = w − u w′ + …", ha="center",
             fontsize=11, color="dimgrey")
    return fig


@_styled
def creep_drainage(R: float = 2.0, h: float = 0.3, a: float = 1.3):
    """Where the fluid goes (not to scale), the creep chapter's key idea: two layers pressed together in the zone
    |x| < a, in one meridian section; their pressure drives the fluid along the layers towards the zone's edge. Top:
    the thin-layer model, whose fluid flows only along the layers and crosses no surface, as if the surfaces beside
    the zone were sealed. Bottom: a joint, whose surfaces beside the zone are free-draining (p = 0): fluid leaves
    through them into the joint space just outside the edge, over about a layer thickness, and the layers creep
    faster. Drawn from the parameters; nothing is computed."""
    fig = BookFigure(figsize=(6.7, 7.4), layout="constrained")
    axes = fig.subplots(2, 1)
    x = np.linspace(-2.6, 2.6, 521)

    def half_gap(s):  # the layers part beyond the zone's edge
        return np.where(np.abs(s) < a, 0.0, (np.asarray(s) ** 2 - a**2) / (4 * R))

    low, up = -half_gap(x), half_gap(x)  # layer 1's and layer 2's surfaces
    flow = {"arrowstyle": "->", "color": "C2", "lw": 1.6}
    for ax, free in zip(axes, (False, True), strict=True):
        ax.fill_between(x, low - h - 0.3, low - h, color="#d9c7a7", lw=0)
        ax.fill_between(x, low - h, low, color="#9ecae1", lw=0)
        ax.fill_between(x, up, up + h, color="#c6dbef", lw=0)
        ax.fill_between(x, up + h, up + h + 0.3, color="#e8dcc4", lw=0)
        ax.plot([-a, a], [0, 0], color="C3", lw=3, solid_capstyle="butt")
        style = {"color": "C0", "lw": 1.2, "ls": "--"} if free else {"color": "black", "lw": 3.0}
        for side in (-1, 1):
            part = side * x >= a
            ax.plot(x[part], low[part], **style)
            ax.plot(x[part], up[part], **style)
            for z in (-0.5 * h, 0.5 * h):  # the flow along each layer, outwards, in the zone
                ax.annotate("", (side * 0.95 * a, z), (side * 0.45 * a, z), arrowprops=flow)
                if free:  # out through the free surface into the joint space, just beyond the edge
                    ax.annotate("", (side * (a + 0.45), 0.0), (side * (a - 0.05), z),
                                arrowprops=flow | {"connectionstyle": f"arc3,rad={-0.2 * side * np.sign(z)}"})
                else:  # on along the layer, under the sealed surface
                    end = a + 0.9
                    ax.annotate("", (side * end, z + np.sign(z) * float(half_gap(end))), (side * (a + 0.05), z),
                                arrowprops=flow | {"lw": 1.2, "ls": ":"})
        ax.text(0, 0, "contact zone", color="C3", ha="center", va="center", fontsize=11,
                bbox={"facecolor": "white", "edgecolor": "none", "pad": 1.5})
        ax.text(0, -h - 0.15, "bone 1", fontsize=11, ha="center", va="center")
        ax.text(0, h + 0.15, "bone 2", fontsize=11, ha="center", va="center")
        ax.text(-2.1, 0, "joint space", fontsize=11, ha="center", va="center", color="dimgrey")
        if free:
            ax.set_title("a joint: free-draining surfaces beside the zone (p = 0)", fontsize=12)
            ax.text(a + 0.15, -0.75, "fluid leaves into the joint space,\nabout one layer thickness\nbeside the edge",
                    color="C2", fontsize=11, va="top")
        else:
            ax.set_title("the thin-layer model: no flux through the surfaces (sealed)", fontsize=12)
            ax.text(a + 0.15, -0.75, "the fluid flows on\nalong the layers only", color="C2", fontsize=11, va="top")
        ax.set(xlim=(-2.6, 2.6), ylim=(-1.5, 1.15), aspect="equal")
        ax.axis("off")
    fig.text(0.5, 0.005, "green: the fluid's flow; red: the contact zone (not to scale)", ha="center", fontsize=11,
             color="dimgrey")
    return fig


_TOPS = {"free-draining": ("-", "C0", "FE, surfaces free-draining"), "sealed": ("--", "C1", "FE, surfaces sealed")}


@_styled
def biphasic_validation(rows=None, checks=None, narrow: bool = False):
    """The biphasic peer against the exact confined-compression series: the creep of the loaded surface under a step
    stress and the stress after a ramp displacement, against t / T_h (T_h = h^2 / H_A k, the consolidation time; FE
    markers, series lines), and the largest error over the stored times against the number of time steps (32
    elements), log-log, with slopes 1 and 2. From the stored validation. ``narrow``: the panels stacked."""
    if rows is None:
        rows, _, checks = biphasic.load()
    fig, axes = _panels(narrow, (9.5, 3.7), (1, 3), panel_height=3.0)
    ts = np.geomspace(1e-3, 3.0, 200)
    panels = (("creep", biphasic_exact.creep(ts), "creep, step stress", "$u(t)/u(\\infty)$"),
              ("relaxation-ramp", biphasic_exact.ramp_relaxation(ts, biphasic.RAMP_TIME),
               f"relaxation, ramp to {biphasic.RAMP_TIME:g}$T_h$", "$\\sigma(t)\\,h/(H_A u_0)$"))
    for ax, (test, series, title, ylabel) in zip(axes[:2], panels, strict=True):
        sel = [r for r in rows if r["test"] == test]
        ax.semilogx(ts, series, "-", color="black", lw=1.2, label="exact series")
        ax.semilogx([r["t_over_tau"] for r in sel], [r["fe"] for r in sel], "o", color="C0", ms=5, label="FE peer")
        ax.set(xlabel="$t/T_h$", ylabel=ylabel, title=title)
    axes[0].legend(loc="upper left")
    conv = checks["convergence"]
    for i, (key, label) in enumerate((("creep/bdf2", "creep, BDF2"), ("creep/be", "creep, BE"),
                                      ("relaxation-ramp/bdf2", "relaxation, BDF2"))):
        c = conv[key]
        axes[2].loglog(c["steps"], c["error_vs_steps"], MARKERS[i], ls=LINESTYLES[i], color=f"C{i}", ms=5, label=label)
    n = np.array([30.0, 240.0])
    axes[2].loglog(n, 1.0 / n, ":", color="grey", lw=1, label="slope 1, 2")
    axes[2].loglog(n, 10.0 / n**2, ":", color="grey", lw=1)
    axes[2].set(xlabel="time steps", ylabel="largest error", title="convergence in time")
    axes[2].set_xticks(conv["creep/bdf2"]["steps"], [str(n) for n in conv["creep/bdf2"]["steps"]])
    axes[2].xaxis.set_minor_formatter(NullFormatter())
    axes[2].legend(loc="lower left")
    return fig


def _thin_curve(rec, t_over_Tc):
    layer2, ramp = biphasic_creep_runs.CASES[rec["case"]]
    return biphasic_creep_runs.thin_layer(layer2, rec["h_over_a"], t_over_Tc, ramp)


@_styled
def biphasic_creep(records=None, case="identical", narrow: bool = False):
    """One case at both h/a: the approach and the contact radius over the zero order's at the full load's t = 0+,
    against t / T_c. The FE peer with the surfaces outside the zone free-draining (solid) and sealed (dashed); the
    zero order with the library's chi (black) and, for a step force, with the printed sum (grey, dotted). From the
    stored runs. ``narrow``: the four panels stacked, the two quantities of one h/a after each other."""
    records = biphasic_creep_runs.load()[1] if records is None else records
    fig, axes = _panels(narrow, (9.5, 6.4), (2, 2), sharex=not narrow, panel_height=2.7)
    if narrow:  # stacked as h/a = first: approach, radius; h/a = second: approach, radius
        axes = axes.reshape(2, 2).T
    ramp = biphasic_creep_runs.CASES[case][1]
    for j, hoa in enumerate(biphasic_creep_runs.H_OVER_A):
        runs = [r for r in records["runs"] if r["case"] == case and r["h_over_a"] == hoa]
        if not runs:
            axes[0, j].set_visible(False)
            axes[1, j].set_visible(False)
            continue
        Tc = 1.0 / runs[0]["chi_library"]
        tt = np.linspace(0.0, 3.0, 121)
        thin = _thin_curve(runs[0], tt)
        a0 = thin["a0"]
        d0 = a0**2 / (4.0 * runs[0]["R"])  # the zero order's approach at t = 0+ under the full force
        for rec in runs:
            style, colour, label = _TOPS[rec["top"]]
            t = np.asarray(rec["history"]["t"]) / Tc
            keep = t <= 3.0 + 1e-9
            axes[0, j].plot(t[keep], np.asarray(rec["history"]["delta"])[keep] / d0, style, color=colour, label=label)
            axes[1, j].plot(t[keep], np.asarray(rec["history"]["a"])[keep] / a0, style, color=colour, label=label)
        axes[0, j].plot(tt, thin["delta"] / d0, "-", color="black", lw=1.2, label="zero order, library $\\chi$")
        axes[1, j].plot(tt, thin["a"] / a0, "-", color="black", lw=1.2, label="zero order, library $\\chi$")
        if ramp == 0:
            printed = biphasic_creep_runs.printed_sum(runs[0], tt)
            axes[0, j].plot(tt, printed["delta"], ":", color="grey", lw=1.6, label="zero order, printed sum")
            axes[1, j].plot(tt, printed["a"], ":", color="grey", lw=1.6, label="zero order, printed sum")
        axes[0, j].set(title=f"$h/a = {hoa:g}$")
        axes[1, j].set(xlabel="$t/T_c$")
        if narrow:
            axes[0, j].set(xlabel="$t/T_c$")
            axes[1, j].set(title=f"$h/a = {hoa:g}$")
    for j in range(2 if narrow else 1):
        axes[0, j].set(ylabel="approach $\\delta/\\delta_0(0^+)$")
        axes[1, j].set(ylabel="contact radius $a/a_0(0^+)$")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2)
    return fig


@_styled
def biphasic_profiles(records=None, case="identical", h_over_a=0.05, times=(0.0, 1.0, 3.0), narrow: bool = False):
    """The contact pressure against r / a0 at a few t / T_c, over the zero order's centre pressure at t = 0+: the FE
    with the surfaces free-draining (solid) and sealed (dashed), and the zero order (black; ``P_0_fin2``). From the
    stored runs. ``narrow``: the panels stacked."""
    records = biphasic_creep_runs.load()[1] if records is None else records
    runs = [r for r in records["runs"] if r["case"] == case and r["h_over_a"] == h_over_a]
    fig, axes = _panels(narrow, (9.5, 3.7), (1, len(times)), sharey=True, panel_height=2.6)
    layer2, ramp = biphasic_creep_runs.CASES[case]
    r = np.asarray(runs[0]["r_profile"])
    thin = biphasic_creep_runs.thin_layer(layer2, h_over_a, times, ramp, r=r)
    p00 = biphasic_creep_runs.thin_layer(layer2, h_over_a, [0.0])["p0"][0]
    a0 = thin["a0"]
    for ax, t, zero in zip(axes, times, thin["profile"], strict=True):
        for rec in runs:
            style, colour, label = _TOPS[rec["top"]]
            i = int(np.argmin(np.abs(np.asarray(rec["t_over_Tc"]) - t)))
            ax.plot(r / a0, np.asarray(rec["profiles"][i]) / p00, style, color=colour, label=label)
        ax.plot(r / a0, zero / p00, "-", color="black", lw=1.2, label="zero order")
        ax.set(xlabel="$r/a_0$", title="$t = 0^+$" if t == 0 else f"$t = {t:g}\\,T_c$", xlim=(0, r[-1] / a0))
    _ylabel(fig, axes, "contact pressure $p/p_0(0, 0^+)$", narrow)
    axes[-1].legend(loc="upper right")
    return fig


@_styled
def biphasic_errors(rows=None, quantity="delta", narrow: bool = False):
    """The zero order's relative error in the approach (or the contact radius, ``quantity="a"``), thin / FE - 1 in %,
    against t / T_c and against t over layer 1's lateral drainage time a0^2 / (H_A k), log-linear, for every stored
    run (markers: the case; filled and dashed: free-draining, open and solid: sealed; colour: h/a), with the 5 % band
    (dotted). From the stored runs. ``narrow``: the panels stacked."""
    rows = biphasic_creep_runs.load()[0] if rows is None else rows
    fig, axes = _panels(narrow, (9.5, 4.6), (1, 2), sharey=True, panel_height=3.2)
    for (c, case) in enumerate(biphasic_creep_runs.CASES):
        for j, hoa in enumerate(biphasic_creep_runs.H_OVER_A):
            for top in ("free-draining", "sealed"):
                sel = [r for r in biphasic_creep_runs.select(rows, case, hoa, top) if r["t_over_Tc"] > 0]
                if not sel:
                    continue
                err = [100 * (r[f"{quantity}_thin"] / r[f"{quantity}_fe"] - 1) for r in sel]
                for ax, key in zip(axes, ("t_over_Tc", "t_over_drainage"), strict=True):
                    ax.semilogx([r[key] for r in sel], err, MARKERS[c], ls=LINESTYLES[0 if top == "sealed" else 1],
                                lw=0.8, color=f"C{j}", ms=6, mfc=f"C{j}" if top == "free-draining" else "none")
    for ax, xlabel in zip(axes, ("$t/T_c$", "$t/(a_0^2/H_A k)$"), strict=True):
        for level in (-5, 5):
            ax.axhline(level, color="grey", lw=0.8, ls=":")
        ax.axhline(0, color="black", lw=0.6)
        ax.set(xlabel=xlabel)
    _ylabel(fig, axes, "zero order / FE − 1 (%), " + ("approach" if quantity == "delta" else "contact radius"), narrow)
    handles = [Line2D([], [], ls="none", marker=MARKERS[c], color="black", mfc="none", ms=6, label=case)
               for c, case in enumerate(biphasic_creep_runs.CASES)]
    handles += [Line2D([], [], ls="-", color=f"C{j}", label=f"$h/a = {h:g}$")
                for j, h in enumerate(biphasic_creep_runs.H_OVER_A)]
    handles += [Line2D([], [], ls="--", marker="o", color="grey", label="free-draining (filled)"),
                Line2D([], [], ls="-", marker="o", mfc="none", color="grey", label="sealed (open)")]
    fig.legend(handles=handles, loc="outside lower center", ncols=2 if narrow else 3)
    return fig
