"""The static explorers of the HTML book: Bokeh layouts whose callbacks, in JavaScript, look up and draw what
:mod:`.tables` computed. The JavaScript lives in ``js/*.js`` beside this module (linted with ESLint, ``make lint``),
read with :mod:`importlib.resources`; the physical explorer's formulas are printed by sympy
(:func:`physical_code`).

Rendering: Bokeh (pinned in requirements.txt). :class:`StaticExplorer` turns a Bokeh layout into an HTML fragment
that embeds it with ``Bokeh.embed.embed_item``; BokehJS itself is copied from the installed bokeh package into
the built book by the book's Sphinx extension (``book/_ext/offline.py``), so no script comes from another host.
Model ids are Bokeh's sequential ones and the fragment's ids are fixed, so a re-executed chapter stores the same
output.
"""

from __future__ import annotations

import json
from functools import cache
from importlib.resources import files

import numpy as np

from ... import first_order, physical, relations, symbolic
from ..sliders import FIRST_ORDER_GRID, LOAD_NAMES, LOADS, PHYSICAL_UNITS, SLIDERS
from .tables import (
    PHYSICAL_LIMIT_STEPS,
    load_first_order,
    load_physical_first_order,
    zero_order_tables,
    zero_order_view,
)

__all__ = ["StaticExplorer", "zero_order_data", "zero_order_static",
           "first_order_static", "physical_static", "physical_code", "physical_data", "PINNED"]


@cache
def _js(name: str) -> str:
    """The JavaScript file ``js/<name>.js`` of this package."""
    return files(__package__).joinpath("js", f"{name}.js").read_text(encoding="utf-8")


class StaticExplorer:
    """A Bokeh layout as an HTML fragment for the book: ``_repr_html_`` gives a ``<div>`` with a fixed id, the
    layout's JSON and a loader that calls ``Bokeh.embed.embed_item`` once BokehJS is there (the book serves it;
    elsewhere the fragment says so instead). ``item`` is the JSON item; ``size`` its length in bytes."""

    def __init__(self, name: str, layout):
        from bokeh.document import Document
        from bokeh.embed import json_item

        self.name = name
        if layout.document is None:
            Document().add_root(layout)
        self.item = json_item(layout, target=f"explorer-{name}")
        self.json = json.dumps(self.item, separators=(",", ":")).replace("</", "<\\/")
        self.size = len(self.json.encode())

    def _repr_html_(self) -> str:
        target = f"explorer-{self.name}"
        missing = ("This explorer runs in the HTML book, which serves BokehJS; in Jupyter, use the live explorer "
                   "below.")
        return (f'<div class="static-explorer" id="{target}" data-explorer="{self.name}"></div>\n'
                f'<script type="application/json" id="{target}-item">{self.json}</script>\n'
                "<script>(function () {\n"
                f'  var id = "{target}";\n'
                "  function show() {\n"
                "    var el = document.getElementById(id);\n"
                f"    if (!window.Bokeh) {{ el.textContent = {json.dumps(missing)}; return; }}\n"
                # the times (ms from navigation start) of each stage, read by tests/browser/test_browser.py:
                # the explorer is interactive once its first drawing is on the screen (a frame after "ready")
                "    var marks = (window.__explorerMarks = window.__explorerMarks || {})[id] = "
                "{start: performance.now()};\n"
                '    var item = JSON.parse(document.getElementById(id + "-item").textContent);\n'
                "    marks.parsed = performance.now();\n"
                "    Bokeh.embed.embed_item(item, id).then(function () {\n"
                "      marks.embedded = performance.now();\n"
                "      Bokeh.documents.forEach(function (doc) {\n"
                f'        var ready = doc.get_model_by_name("{self.name}-ready");\n'
                '        if (ready !== null && ready.text === "") { ready.text = "ready"; }\n'
                "      });\n"
                "      marks.ready = performance.now();\n"
                "      requestAnimationFrame(function () { requestAnimationFrame(function () {\n"
                "        marks.drawn = performance.now();\n"
                "        if (window.__explorerDrawn === undefined) { window.__explorerDrawn = marks.drawn; }\n"
                "      }); });\n"
                "    });\n"
                "  }\n"
                # the explorer's element is above this script and BokehJS is loaded in the page's head: embed now,
                # not after the rest of the page and its deferred scripts (MathJax) have run
                "  show();\n"
                "})();</script>\n")

    def __repr__(self) -> str:
        return f"<static explorer {self.name!r}: {self.size / 1e6:.2f} MB of JSON>"


def _widgets(name, keys=None):
    """Bokeh sliders (and the load's radio buttons) for the static explorer ``name``, from :data:`SLIDERS`."""
    from bokeh.models import RadioButtonGroup, Slider

    out = {}
    for key, (value, low, high, step, label) in SLIDERS[name].items():
        if keys is not None and key not in keys:
            continue
        if key == "load":
            out[key] = RadioButtonGroup(labels=list(LOADS), active=list(LOADS).index(value), name=key)
        else:
            out[key] = Slider(start=low, end=high, value=value, step=step, title=label, name=key,
                              sizing_mode="stretch_width")
    return out


#: the narrowest a plot of an explorer gets (CSS pixels): two side by side need 2 x 300 px and more; on a narrower
#: screen (a phone) they wrap, one under the other, so that no title is clipped and no tick labels overlap
MIN_PLOT_PX = 300
#: a row of an explorer's layout wraps its items when they do not fit side by side (Bokeh lays rows out as CSS flex)
_WRAP = [":host { flex-wrap: wrap; }"]


def _row(items, **kwargs):
    from bokeh.layouts import row

    return row(items, sizing_mode="stretch_width", stylesheets=_WRAP, **kwargs)


#: on a narrow screen, the plots of a ``pinned`` explorer come first and stay in view (under the page's header)
#: while the reader scrolls through the controls below them and moves one
PINNED = "explorer-pinned-plots"
_PIN = [f"@media (max-width: 720px) {{ .{PINNED} {{ order: -1; position: sticky; "
        "top: var(--pst-header-height, 4rem); z-index: 5; background: var(--pst-color-background, #fff); } }"]


def _figure(title, x_label, y_label, **kwargs):
    from bokeh.plotting import figure

    # three tools: each tool is a model and a view that BokehJS builds before the first frame; box zoom and save
    # cost the first-order page (four plots) a quarter of its time to interactive, measured side by side (0.73)
    fig = figure(title=title, x_axis_label=x_label, y_axis_label=y_label, height=330, sizing_mode="stretch_width",
                 min_width=MIN_PLOT_PX, tools="pan,wheel_zoom,reset", toolbar_location="above", **kwargs)
    fig.toolbar.autohide = True
    fig.title.text_font_size = "12pt"
    return fig


def _assemble(name, controls, plots, div, code, args, beside=False, titles=None, pinned=False):
    """Lay out sliders, plots and text (under the plots, or ``beside`` them); run ``code`` on every change and once
    when the page is ready. ``titles`` labels controls that have no title of their own (button groups), above them;
    ``pinned`` puts the plots (one row, the text under it) first on a narrow screen and keeps them in view while the
    controls scroll (:data:`PINNED`)."""
    from bokeh.document import Document
    from bokeh.layouts import column
    from bokeh.models import CustomJS, Div

    callback = CustomJS(args=args | {"controls": controls}, code=_js('prelude') + code)
    for widget in controls.values():
        widget.js_on_change("active" if hasattr(widget, "active") else "value", callback)
    widgets = []
    for key, widget in controls.items():
        widget.min_width = 200  # two sliders a row on a wide screen, one on a phone
        title = (titles or {}).get(key)
        widgets.append(column(Div(text=title), widget, sizing_mode="stretch_width", min_width=200) if title
                       else widget)
    rows = [_row(widgets[n:n + 2]) for n in range(0, len(widgets), 2)]
    # the loader sets this hidden Div's text once the explorer is on the page: the first drawing is the browser's
    ready = Div(text="", visible=False, name=f"{name}-ready")
    ready.js_on_change("text", callback)
    if pinned:
        body = [_row(plots, css_classes=[PINNED]), div]
    elif beside:
        div.min_width = MIN_PLOT_PX
        body = [_row([*plots, div])]
    else:  # plots: one row, or a list of rows
        rows_of_plots = plots if isinstance(plots[0], list) else [plots]
        body = [*(_row(p) for p in rows_of_plots), div]
    layout = column(*rows, *body, ready, sizing_mode="stretch_width", name=name, stylesheets=_PIN if pinned else [])
    Document().add_root(layout)
    return StaticExplorer(name, layout)


def _legend_below(fig):
    """Move a figure's legend under the plot, in one row, so that it hides no curve."""
    legend = fig.legend[0]
    fig.center.remove(legend)
    legend.orientation = "horizontal"
    legend.label_text_font_size = "9pt"
    legend.border_line_alpha = 0
    fig.add_layout(legend, "below")


def _float32(**arrays):
    return {k: np.ascontiguousarray(v, dtype=np.float32).ravel() for k, v in arrays.items()}


def zero_order_data(T) -> dict:
    """What the zero-order explorer's JavaScript gets as ``T``: the tables of :func:`zero_order_tables` in single
    precision, flattened, with the largest zone and centre pressure over t (its fixed scales)."""
    if not np.allclose(np.diff(T["rho"]), T["rho"][1] - T["rho"][0]):
        raise ValueError("the browser's interpolation needs a uniform rho grid")
    data = _float32(e1=T["e1"], chi=T["chi"], t=T["t"], rho=T["rho"], b1=T["b1"], P1=T["P1"], length=T["length"],
                    beta=T["beta"], scale=T["scale"], approach=T["approach"])
    data |= _float32(b1max=T["b1"].max(axis=2), P1max=T["P1"][..., 0].max(axis=2))  # over t: the fixed scales
    return data | {"nload": len(T["load"]), "loads": [LOAD_NAMES[n] for n in T["load"]]}


def zero_order_static(tables=None) -> StaticExplorer:
    """The zero-order explorer for the static book: sliders e1, chi, t and the load, over
    :func:`zero_order_tables` (computed here, about 2 s, unless given)."""
    from bokeh.models import ColorBar, ColumnDataSource, Div, LinearColorMapper, Range1d
    from bokeh.palettes import Viridis256

    T = zero_order_tables() if tables is None else tables
    data = zero_order_data(T)
    controls = _widgets("zero-order")
    zone, zone0 = ColumnDataSource({"x": [], "y": []}), ColumnDataSource({"x": [], "y": []})
    prof = ColumnDataSource({"x1": [], "x2": [], "p": []}, name="zero-order-profile")
    image = ColumnDataSource({"xs": [], "ys": [], "color": []})
    palette = list(Viridis256[::16])  # 16 levels
    mapper = LinearColorMapper(palette=palette, low=0.0, high=1.0)
    # the contour plot's ranges follow only an invisible box (the largest zone over t, set by the callback), keeping
    # the ellipse's true shape (match_aspect) while t moves; the box starts at the default view's, so the first
    # drawing has its axes before the callback runs
    view = zero_order_view(T, *(SLIDERS["zero-order"][k][0] for k in ("e1", "chi", "load", "t")))
    i = int(np.argmin(np.abs(T["e1"] - SLIDERS["zero-order"]["e1"][0])))
    c = int(np.argmin(np.abs(T["chi"] - SLIDERS["zero-order"]["chi"][0])))
    ell = list(T["load"]).index(SLIDERS["zero-order"]["load"][0])
    bmax = float(T["length"][i] * T["b1"][c, ell].max())
    half = (1.1 * bmax, 1.1 * bmax / view["beta"])
    frame = ColumnDataSource({"x": [-half[0], half[0]], "y": [-half[1], half[1]]}, name="zero-order-frame")
    left = _figure("pressure P⁽⁰⁾(x, t)", "x₁", "x₂", match_aspect=True)
    box = left.scatter("x", "y", source=frame, alpha=0, size=1)
    left.x_range.renderers = left.y_range.renderers = [box]
    left.patches("xs", "ys", source=image, fill_color="color", line_color=None)
    left.line("x", "y", source=zone, color="black", line_width=1.5)
    left.line("x", "y", source=zone0, color="white", line_dash="dashed", line_width=1.5)
    left.add_layout(ColorBar(color_mapper=mapper, width=10, title="P⁽⁰⁾"), "right")
    top = float(T["scale"][i] * T["P1"][c, ell, :, 0].max())
    right = _figure("pressure along the axes", "coordinate", "P⁽⁰⁾",
                    x_range=Range1d(-1.05 * bmax / view["beta"], 1.05 * bmax / view["beta"]),
                    y_range=Range1d(0.0, 1.05 * top))
    right.line("x1", "p", source=prof, color="#1f77b4", line_width=2, legend_label="along x₁ (x₂ = 0)")
    right.line("x2", "p", source=prof, color="#ff7f0e", line_width=2, legend_label="along x₂ (x₁ = 0)")
    _legend_below(right)
    div = Div(text="", sizing_mode="stretch_width", name="text")
    args = {"T": data, "zone": zone, "zone0": zone0, "prof": prof, "map": image, "mapper": mapper, "div": div,
            "palette": palette, "frame": frame, "prange": {"x": right.x_range, "y": right.y_range}}
    return _assemble("zero-order", controls, [left, right], div, _js('zero-order'), args)


#: the zero-order pressure the first-order explorer subtracts: P0 at rho = sqrt(x1^2 + beta0^2 x2^2) / b0 on this
#: many uniform rho points (interpolated by the browser, cubic: 4e-6 of the centre pressure at most, against the
#: 0.01 to 1 % that the first order changes)
ZERO_ORDER_RHO = 201


def _first_order_differences(T):
    """What the first-order explorer's difference plots need: the zero-order pressure on a uniform rho grid per
    (e1, t), ``ZR``, and per (e1, e2) the extremes over eps and t (valid and doubtful views) of the zone's radius
    change ``100 (r/r0 - 1)`` and of the pressure change ``100 (P - P0) / P0(0)`` along both axes."""
    from ...loads import StepLoad
    from ...model import ContactModel
    from ...zero_order import solve

    g, rho = FIRST_ORDER_GRID, np.linspace(0.0, 1.0, ZERO_ORDER_RHO)
    status, S, psi = np.asarray(T["status"]), np.asarray(T["scalars"], dtype=float), np.asarray(T["psi"])
    b, beta = S[..., 0], S[..., 1]
    x, y = (b[..., None] * T["R"] * f for f in (np.cos(psi), np.sin(psi) / beta[..., None]))
    theta = np.arctan2(y, x)
    b0, beta0 = (np.asarray(T["Z"], dtype=float)[None, :, None, :, n, None] for n in (0, 1))
    radius = 100 * (np.hypot(x, y) * np.sqrt(np.cos(theta) ** 2 + (beta0 * np.sin(theta)) ** 2) / b0 - 1)
    ZR = np.zeros((len(T["e1"]), len(T["t"]), rho.size))
    pressure = np.full(np.shape(T["P1"])[:4] + (2 * np.shape(T["P1"])[4],), np.nan)
    for i, e1 in enumerate(T["e1"]):
        z = solve(ContactModel(float(e1), 1.0, g["mu"], g["chi"]), StepLoad(g["F"]), T["t"])
        for k, t in enumerate(T["t"]):
            ZR[i, k] = z.pressure(rho * z.b[k], 0.0, t=[t])[0]
            x1 = np.nan_to_num(S[:, i, :, k, 5, None]) * np.asarray(T["u"])  # extent u, along both axes (views
            # outside the model have no extent: 0 here, and no values below)
            P0 = [z.pressure(x1.ravel(), 0.0, t=[t])[0].reshape(x1.shape),
                  z.pressure(0.0, x1.ravel(), t=[t])[0].reshape(x1.shape)]
            pressure[:, i, :, k] = 100 * np.concatenate([T["P1"][:, i, :, k] - P0[0], T["P2"][:, i, :, k] - P0[1]],
                                                        axis=-1) / ZR[i, k, 0]
    shown = status <= 1
    extremes = np.zeros((len(T["e1"]), len(T["e2"]), 4))
    for values, n in ((radius, 0), (pressure, 2)):
        v = np.where(shown[..., None], values, np.nan)
        with np.errstate(invalid="ignore"):
            low, high = np.nanmin(v, axis=(0, 3, 4)), np.nanmax(v, axis=(0, 3, 4))
        extremes[..., n], extremes[..., n + 1] = np.nan_to_num(low, nan=-1.0), np.nan_to_num(high, nan=1.0)
    return {"ZR": ZR, "extremes": extremes}


def first_order_static(tables=None) -> StaticExplorer:
    """The first-order explorer for the static book: sliders eps, e1, e2, t over the stored views
    (:func:`load_first_order`, or ``tables`` from :func:`first_order_tables`), with the first order's change from
    zero order magnified beneath (:func:`_first_order_differences`)."""
    from bokeh.models import ColumnDataSource, Div, Range1d

    T = load_first_order() if tables is None else tables
    D = _first_order_differences(T)
    data = _float32(eps=T["eps"], e1=T["e1"], e2=T["e2"], t=T["t"], psi=T["psi"], u=T["u"], R=T["R"], P1=T["P1"],
                    P2=T["P2"], scalars=T["scalars"], Z=T["Z"], ZP1=T["ZP1"], ZP2=T["ZP2"], ZR=D["ZR"],
                    extremes=D["extremes"])
    data |= {"status": np.ascontiguousarray(T["status"], dtype=np.int8).ravel(),
             "message": np.ascontiguousarray(T["message"], dtype=np.int16).ravel(), "messages": list(T["messages"])}
    controls = _widgets("first-order")
    zone, zone0 = ColumnDataSource({"x": [], "y": []}, name="first-order-zone"), ColumnDataSource({"x": [], "y": []})
    prof = ColumnDataSource({"x": [], "p1": [], "p2": []}, name="first-order-profile")
    prof0 = ColumnDataSource({"x": [], "p1": [], "p2": []})
    radius = ColumnDataSource({"angle": [], "change": []}, name="first-order-radius")
    dprof = ColumnDataSource({"x": [], "d1": [], "d2": []}, name="first-order-difference")
    left = _figure("contact zone", "x₁", "x₂", match_aspect=True)
    left.line("x", "y", source=zone, color="#1f77b4", line_width=2, legend_label="first order")
    left.line("x", "y", source=zone0, color="grey", line_dash="dashed", legend_label="zero order")
    _legend_below(left)
    right = _figure("pressure along the axes", "coordinate", "P")
    right.line("x", "p1", source=prof, color="#1f77b4", line_width=2, legend_label="along x₁")
    right.line("x", "p2", source=prof, color="#ff7f0e", line_width=2, legend_label="along x₂")
    right.line("x", "p1", source=prof0, color="#1f77b4", line_dash="dotted", legend_label="zero order")
    right.line("x", "p2", source=prof0, color="#ff7f0e", line_dash="dotted")
    _legend_below(right)
    # the change from zero order, magnified; y ranges fixed over eps and t for this e1, e2 (set by the callback from
    # the tables' extremes), so that eps = 0.15 and -0.15 show changes of opposite sign on one scale
    dr = _figure("change of the zone radius", "polar angle θ (degrees) from x₁",
                 "r(θ)/r⁽⁰⁾(θ) − 1 (%)", x_range=Range1d(0.0, 90.0), y_range=Range1d(-1.0, 1.0))
    dr.line("angle", "change", source=radius, color="#1f77b4", line_width=2)
    dp = _figure("change of the pressure", "coordinate", "(P − P⁽⁰⁾)/P⁽⁰⁾(0, t) (%)",
                 y_range=Range1d(-1.0, 1.0))
    dp.line("x", "d1", source=dprof, color="#1f77b4", line_width=2, legend_label="along x₁")
    dp.line("x", "d2", source=dprof, color="#ff7f0e", line_width=2, legend_label="along x₂")
    _legend_below(dp)
    div = Div(text="", sizing_mode="stretch_width", name="text")
    args = {"T": data, "zone": zone, "zone0": zone0, "prof": prof, "prof0": prof0, "radius": radius, "dprof": dprof,
            "ranges": {"radius": dr.y_range, "pressure": dp.y_range}, "div": div,
            "warn": 100 * first_order.ACCURACY_WARN}
    return _assemble("first-order", controls, [[left, right], [dr, dp]], div, _js('first-order'), args)


def physical_code() -> str:
    """The physical explorer's formulas as JavaScript, printed by sympy from :func:`symbolic.physical_zero_order`."""
    import sympy as sp

    d = symbolic.physical_zero_order()
    lines = [f"const {name} = value({json.dumps(name)}) * {PHYSICAL_UNITS[name]!r};" for name in d["symbols"]]
    for condition, message in d["checks"]:
        lines.append(f"if (!({sp.jscode(condition)})) return {json.dumps('outside the model: ' + message)};")
    lines += [f"const {name} = {sp.jscode(expr)};" for name, expr in d["steps"].items()]
    # the tangential weight of the consistent reading (physical.Joint.tangential_term): tau of relations, in the
    # model's units as Joint.eps_hat scales it; the other readings' weights are 0, -eps_hat and eps_hat
    v = d["symbols"]
    t1, t2 = (relations.tangential(v[f"h{n}"], v[f"mu{n}"]) for n in (1, 2))
    c1, c2 = (relations.compliance(v[f"h{n}"], v[f"mu{n}"]) for n in (1, 2))
    consistent = (relations.consistent_weight(t1, c1, t2, c2) * sp.Symbol("mu") ** sp.Rational(2, 3)
                  * v["F"] ** sp.Rational(1, 3))
    lines.append(f"const eps_hat_consistent = {sp.jscode(consistent)};")
    lines.append("return {" + ", ".join([*d["steps"], "eps_hat_consistent"]) + "};")
    limits = [{"name": L.name, "limit": L.limit, "what": L.what, "why": L.why,
               "step": PHYSICAL_LIMIT_STEPS[L.name][0], "at_t": PHYSICAL_LIMIT_STEPS[L.name][1] == "t"}
              for L in physical.LIMITS]
    findings = f"""const LIMITS = {json.dumps(limits)};
// the limits of the model that a view exceeds, in the words of cartilage.physical.Limit.message
const findings = r => LIMITS.filter(L => r[L.step] > L.limit).map(L => ({{name: L.name, value: r[L.step],
  t: L.at_t ? value("t") : 0, message: L.what + " is " + num(r[L.step], 2) + " at t = " + (L.at_t ? value("t") : 0)
  + " s, beyond the model's limit " + L.limit + ": " + L.why}}));
"""
    return "const evaluate = () => {\n" + "\n".join("  " + line for line in lines) + "\n};\n" + findings


def physical_data(tables) -> dict:
    """What the physical explorer's JavaScript gets as ``P``: the first order at the instant of loading
    (:func:`physical_first_order_tables`), in single precision, flattened."""
    data = _float32(e1=tables["e1"], e2=tables["e2"], eps_hat=tables["eps_hat"], psi=tables["psi"],
                    scalars=tables["scalars"], beta=tables["beta"], R=tables["R"])
    return data | {"status": np.ascontiguousarray(tables["status"], dtype=np.int8).ravel(),
                   "message": np.ascontiguousarray(tables["message"], dtype=np.int16).ravel(),
                   "messages": list(tables["messages"]), "warn": 100 * first_order.ACCURACY_WARN}


def physical_static(tables=None) -> StaticExplorer:
    """The physical-units explorer for the static book: twelve sliders, the zero-order closed form evaluated by
    the browser (:func:`physical_code`), and, in the reading of the tangential term the reader picks, the first order
    at the instant of loading from the stored views (:func:`load_physical_first_order`, or ``tables``)."""
    from bokeh.models import ColumnDataSource, Div, RadioButtonGroup

    T = load_physical_first_order() if tables is None else tables
    controls = _widgets("physical") | {"kinematics": RadioButtonGroup(
        labels=list(physical.KINEMATICS), active=physical.KINEMATICS.index(physical.DEFAULT_KINEMATICS),
        name="kinematics")}
    zone, zone0 = ColumnDataSource({"x": [], "y": []}, name="physical-zone"), ColumnDataSource({"x": [], "y": []})
    zone1 = ColumnDataSource({"x": [], "y": []}, name="physical-first-order")
    fig = _figure("contact zone", "x₁ (mm)", "x₂ (mm)", match_aspect=True)
    fig.line("x", "y", source=zone, color="#1f77b4", line_width=2, legend_label="zero order at t")
    fig.line("x", "y", source=zone0, color="#1f77b4", line_dash="dashed", legend_label="at t = 0")
    fig.line("x", "y", source=zone1, color="#d62728", line_width=2, line_dash="dotted",
             legend_label="first order, t = 0")
    _legend_below(fig)
    div = Div(text="", sizing_mode="stretch_width", name="text")
    args = {"zone": zone, "zone0": zone0, "zone1": zone1, "div": div, "kinematics": list(physical.KINEMATICS),
            "P": physical_data(T)}
    titles = {"kinematics": "<b>Reading of the tangential term</b> (the formulation chapter's box of readings)"}
    return _assemble("physical", controls, [fig], div, physical_code() + _js('physical'), args, titles=titles,
                     pinned=True)
