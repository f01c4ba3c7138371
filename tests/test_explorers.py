"""The static explorers (cartilage.site.explorers) against independent computations: the zero-order lookup against
zero_order.solve, the stored first-order views against a recomputation and against a finer time step, the physical
closed form against physical.solve; the live explorers' messages instead of tracebacks; budgets and determinism.

What the browser does with these tables is checked in tests/browser/test_browser.py."""

import functools
import json
import math
import os
import random
import re
import subprocess
import sys
import warnings

import numpy as np
import pytest
import slider_units  # noqa: E402 (tests/slider_units.py)

from cartilage import ContactModel, RampLoad, StepLoad, first_order, physical, symbolic, zero_order
from cartilage.site import explorers, figures
from cartilage.studies import presets

RNG = np.random.default_rng(20261214)


@pytest.fixture(scope="module")
def zero_tables():
    return explorers.zero_order_tables()


@pytest.fixture(scope="module")
def stored():
    return explorers.load_first_order()


def test_zero_order_lookup_equals_the_closed_form(zero_tables):
    """The e1-scaling of the module docstring, at 60 random slider settings: the lookup equals zero_order.solve along
    both axes (measured 1.8e-15 relative to the peak; tolerance 1e-13)."""
    g = explorers.ZERO_ORDER_GRID
    worst = 0.0
    for _ in range(60):
        e1, chi, t = (float(RNG.choice(g[k])) for k in ("e1", "chi", "t"))
        load = str(RNG.choice(g["load"]))
        view = explorers.zero_order_view(zero_tables, e1, chi, load, t)
        history = StepLoad(1.0) if load == "step" else RampLoad(0.5, t_hold=2.0)
        sol = zero_order.solve(ContactModel(e1, 0.8, g["mu"], chi), history, [t])
        peak = max(sol.pressure(0.0, 0.0)[0], 1e-300)
        worst = max(worst, np.abs(sol.pressure(view["r"], 0.0)[0] - view["P"]).max() / peak,
                    np.abs(sol.pressure(0.0, view["r"] / view["beta"])[0] - view["P"]).max() / peak)
        assert view["b"] == pytest.approx(sol.b[0], rel=1e-13, abs=1e-300)
        assert view["delta"] == pytest.approx(sol.delta[0], rel=1e-13, abs=1e-300)
        assert view["beta"] == pytest.approx(sol.beta[0], rel=1e-14)
    assert worst < 1e-13


#: each run recomputes a fresh random sample of the 936 stored first-order runs, drawn with this seed
SAMPLE_SEED = int(os.environ.get("SAMPLE_SEED", random.SystemRandom().randrange(10**6)))


def test_a_random_sample_of_the_stored_first_order_runs_recomputes(stored):
    """24 (eps, e1, e2) runs drawn anew every time (SAMPLE_SEED repeats a draw): each recomputed run equals its
    stored views (float32 storage: 6e-8 relative; tolerance 1e-6) with the same status and message."""
    g = explorers.FIRST_ORDER_GRID
    draw = np.random.default_rng(SAMPLE_SEED)
    picks = [tuple(int(draw.integers(g[k].size)) for k in ("eps", "e1", "e2")) for _ in range(24)]
    print(f"first-order runs recomputed: {picks} (SAMPLE_SEED={SAMPLE_SEED})")
    for a, i, j in picks:
        grid = dict(g, eps=g["eps"][[a]], e1=g["e1"][[i]], e2=g["e2"][[j]])
        fresh = explorers.first_order_tables(grid)
        where = f"eps={g['eps'][a]}, e1={g['e1'][i]}, e2={g['e2'][j]} (SAMPLE_SEED={SAMPLE_SEED})"
        assert np.array_equal(stored["status"][a, i, j], fresh["status"][0, 0, 0]), where
        for name in ("R", "P1", "P2", "scalars"):
            old, new = stored[name][a, i, j].astype(float), fresh[name][0, 0, 0]
            assert np.array_equal(np.isnan(old), np.isnan(new)), (name, where)
            ok = ~np.isnan(new)
            if ok.any():
                assert np.abs(old[ok] - new[ok]).max() < 1e-6 * np.abs(new[ok]).max(), (name, where)
        m_old, m_new = stored["message"][a, i, j], fresh["message"][0, 0, 0]
        assert (m_old < 0) == (m_new < 0), where
        if m_new >= 0:
            assert stored["messages"][m_old] == fresh["messages"][m_new], where


def test_zero_order_lookup_rejects_values_off_the_grid(zero_tables):
    with pytest.raises(ValueError, match="e1 = 0.61 is not one of the explorer's values"):
        explorers.zero_order_view(zero_tables, 0.61, 1.0, "step", 3.0)
    with pytest.raises(ValueError, match="load = 'hold'"):
        explorers.zero_order_view(zero_tables, 0.6, 1.0, "hold", 3.0)


def test_stored_first_order_views_recompute(stored):
    """A coarse sub-grid recomputed now equals the stored views (float32 storage: 6e-8 relative; tolerance 1e-6),
    with the same status and messages."""
    grid = dict(explorers.FIRST_ORDER_GRID, eps=np.array([-0.15, 0.05, 0.15]), e1=np.array([0.2, 0.6]),
                e2=np.array([0.75, 2.0]))
    fresh = explorers.first_order_tables(grid)
    index = {k: [int(np.argmin(np.abs(stored[k] - v))) for v in grid[k]] for k in ("eps", "e1", "e2")}
    pick = np.ix_(index["eps"], index["e1"], index["e2"])
    assert np.array_equal(stored["status"][pick], fresh["status"])
    for name in ("R", "P1", "P2", "scalars"):
        old, new = stored[name][pick].astype(float), fresh[name]
        assert np.array_equal(np.isnan(old), np.isnan(new)), name
        ok = ~np.isnan(new)
        scale = np.abs(new[ok]).max()
        assert np.abs(old[ok] - new[ok]).max() < 1e-6 * scale, name
    for a in range(3):
        for i in range(2):
            for j in range(2):
                m_old, m_new = stored["message"][pick][a, i, j], fresh["message"][a, i, j]
                assert (m_old < 0) == (m_new < 0)
                if m_new >= 0:
                    assert stored["messages"][m_old] == fresh["messages"][m_new]


@pytest.mark.parametrize("eps, e1, e2, t", [(0.05, 0.6, 0.75, 3.0), (0.1, 1.0, 0.25, 10.0), (-0.05, 0.4, 1.25, 1.0),
                                            (0.15, 0.9, 0.5, 6.0)])
def test_first_order_views_against_a_finer_time_step(stored, eps, e1, e2, t):
    """The stored views (time step 0.05) against first_order.solve with step 0.01: measured at most 1.2e-6 (approach),
    4.1e-7 (contour), 2.1e-5 (pressure, relative to its peak); tolerances ten times that."""
    view = explorers.first_order_view(stored, eps, e1, e2, t)
    assert view["status"] == "valid"
    grid = np.linspace(0.0, t, int(round(t * 100)) + 1)
    sol = first_order.solve(ContactModel(e1, e2, 2.0, 1.0, eps), StepLoad(1.0), grid)
    x1, x2 = sol.boundary(4 * (stored["psi"].size - 1) + 1)
    q = stored["psi"].size
    assert abs(sol.delta[-1] / view["delta"] - 1) < 1.2e-5
    assert np.abs(x1[-1, :q] - view["x1"][:q]).max() < 4e-6 * view["x1"][0]
    assert np.abs(x2[-1, :q] - view["x2"][:q]).max() < 4e-6 * view["x2"][q - 1]
    peak = view["P1"].max()
    assert np.abs(sol.pressure(view["x"], 0.0, t=[t])[0] - view["P1"]).max() < 2.2e-4 * peak
    assert np.abs(sol.pressure(0.0, view["x"], t=[t])[0] - view["P2"]).max() < 2.2e-4 * peak
    z = zero_order.solve(ContactModel(e1, e2, 2.0, 1.0), StepLoad(1.0), [t])
    assert view["delta0"] == pytest.approx(z.delta[0], rel=1e-6)
    assert np.abs(z.pressure(view["x0"], 0.0)[0] - view["P01"]).max() < 1e-6 * z.pressure(0.0, 0.0)[0]


def test_first_order_view_outside_the_model_says_why(stored):
    """The live explorer's traceback of issue 10 (eps = 0.15, e1 = 0.2, e2 = 2): the view carries the library's words,
    which are those of first_order.solve itself."""
    view = explorers.first_order_view(stored, 0.15, 0.2, 2.0, 3.0)
    assert view["status"] == "outside the model"
    with pytest.raises(first_order.ValidityError) as error:
        first_order.solve(ContactModel(0.2, 2.0, 2.0, 1.0, 0.15), StepLoad(1.0), np.linspace(0, 3, 61))
    assert str(error.value) in view["text"] and "unbounded" in view["text"]
    assert "x1" not in view  # nothing of the first order is drawn


def test_first_order_counts(stored):
    counts = explorers.first_order_counts(stored)
    status = stored["status"]
    assert counts["views"] == f"{status.size:,}" and status.size == 13 * 9 * 8 * 11
    assert int(counts["outside"].replace(",", "")) == int(np.sum(status >= 2)) > 0


def test_live_explorers_give_messages_not_tracebacks():
    """30 random settings of the live first-order sliders (the issue found 25 tracebacks in 120): each gives a figure
    or a message; the issue's example gives the unbounded-zone message."""
    fig, text = explorers.explain(figures.first_order_explorer, eps=0.15, e1=0.2, e2=2.0, t=3.0)
    assert fig is None and text.startswith("outside the model:") and "unbounded" in text
    spec, steps = explorers.SLIDERS["first-order"], explorers.LIVE_STEPS["first-order"]
    outcomes = []
    for _ in range(30):
        kwargs = {k: float(RNG.choice(np.arange(spec[k][1], spec[k][2] + 1e-9, steps[k]))) for k in spec}
        fig, text = explorers.explain(figures.first_order_explorer, **kwargs)
        assert (fig is None) == text.startswith(("outside the model:", "not converged:")), (kwargs, text)
        outcomes.append(fig is None)
    assert 0 < sum(outcomes) < len(outcomes)  # both kinds occur on these sliders


def test_live_explorers_build():
    pytest.importorskip("ipywidgets")
    for name, spec in explorers.SLIDERS.items():
        widget = explorers.live(name)
        values = {c.description: c.value for c in widget.widget.children if hasattr(c, "description")}
        assert len(values) >= len(spec)
    with pytest.raises(ValueError, match="name = 'second-order'"):
        explorers.live("second-order")


UNITS_FROM_LABELS = slider_units.from_labels(explorers.SLIDERS["physical"])


def test_slider_units_are_what_their_labels_say():
    """The browser multiplies each slider by explorers.PHYSICAL_UNITS; the label says the unit to the reader. A
    wrong factor (1e-14 for 1e-15) fails here, whatever the rest of the code does with it."""
    assert UNITS_FROM_LABELS == pytest.approx(explorers.PHYSICAL_UNITS, rel=1e-12, abs=0)
    assert UNITS_FROM_LABELS["k1"] == pytest.approx(1e-15, rel=1e-12, abs=0)  # the label's 10⁻¹⁵ m⁴/(N s) itself


def _physical_reference(values):
    """physical.solve at the slider values, converted to SI by the labels' units."""
    si = {k: v * UNITS_FROM_LABELS[k] for k, v in values.items()}
    layers = tuple(physical.Layer(thickness=si[f"h{n}"], shear_modulus=si[f"mu{n}"], permeability=si[f"k{n}"])
                   for n in (1, 2))
    joint = physical.Joint(layers=layers, radii=((si["R11"], si["R21"]), (si["R12"], si["R22"])))
    load = StepLoad(si["F"])
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", physical.ValidityWarning)  # compared below, as findings
        res = physical.solve(joint, load, [0.0, si["t"]], order=0)
    return joint, res, presets.groups(joint, load)


def _random_settings(n, rng=None):
    """n random settings of the physical sliders, from ``rng`` (a test that must see the same settings whatever
    ran before it in its process, as under pytest-xdist, passes its own seeded generator)."""
    rng = RNG if rng is None else rng
    spec = explorers.SLIDERS["physical"]
    for _ in range(n):
        values = {k: float(rng.uniform(low, high)) for k, (_, low, high, _, _) in spec.items()}
        values["t"] = float(rng.uniform(1.0, spec["t"][2]))
        yield values


def test_physical_closed_form_equals_physical_solve():
    """The sympy formulas the browser evaluates against physical.solve and presets.groups at 40 random slider
    settings (both orientations; double precision: 1e-10 relative), findings (the limits exceeded) included."""
    checked = swapped = with_findings = 0
    for values in _random_settings(400):
        mine = explorers.physical_values(**values)
        try:
            joint, res, g = _physical_reference(values)
        except ValueError as error:
            assert "invalid" in mine, (values, error)
            continue
        assert "invalid" not in mine, values
        checked += 1
        swapped += joint.swapped
        assert bool(mine["swapped"]) == joint.swapped
        for name, ref in (("semi_axis_1_0", res.semi_axes[0, 0]), ("semi_axis_2_0", res.semi_axes[0, 1]),
                          ("semi_axis_1_t", res.semi_axes[1, 0]), ("semi_axis_2_t", res.semi_axes[1, 1]),
                          ("peak_0", res.peak_pressure[0]), ("approach_0", res.approach[0]),
                          ("strain_0", res.strain[0]), ("strain_t", res.strain[1]), ("e1", g["e1"]), ("mu", g["mu"]),
                          ("chi", g["chi"]), ("creep_time", g["creep_time"]),
                          ("eps_hat", joint.eps_hat(values["F"], "horizontal"))):
            assert mine[name] == pytest.approx(ref, rel=1e-10), name
        if g["e2"] is None:
            assert mine["e2_squared"] <= 0
        else:
            assert math.sqrt(mine["e2_squared"]) == pytest.approx(g["e2"], rel=1e-10)
        assert mine["findings"] == [f.message for f in res.validity]
        with_findings += bool(res.validity)
        if checked == 40:
            break
    assert checked == 40 and 0 < swapped < checked and with_findings > 0


NODE = __import__("shutil").which("node")


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the generated JavaScript is not run")
def test_the_generated_javascript_shows_what_physical_solve_computes():
    """The browser's own code, run by Node.js at 30 random slider settings: the approach, semi-axes and peak
    pressure it shows, and the limits it says are exceeded, against physical.solve with the labels' units
    (1e-10 relative: double precision both sides). A wrong formula in the JavaScript (b1 for b1^2) fails here."""
    settings = list(_random_settings(30))
    script = ["const num = (v, d) => Number(v).toPrecision(d);", "let values = {};",
              "const value = key => values[key];", explorers.physical_code(), "const out = [];"]
    script += [f"values = {json.dumps(v)}; {{ const r = evaluate(); out.push(typeof r === 'string' ? {{invalid: r}} "
               f": {{r: r, findings: findings(r)}}); }}" for v in settings]
    script.append("console.log(JSON.stringify(out));")
    shown = json.loads(subprocess.run([NODE, "-e", "\n".join(script)], capture_output=True, text=True,
                                      check=True).stdout)
    checked = 0
    for values, js in zip(settings, shown, strict=True):
        try:
            joint, res, _ = _physical_reference(values)
        except ValueError:
            assert "invalid" in js
            continue
        r = js["r"]
        for name, ref in (("approach_0", res.approach[0]), ("semi_axis_1_0", res.semi_axes[0, 0]),
                          ("semi_axis_2_0", res.semi_axes[0, 1]), ("semi_axis_1_t", res.semi_axes[1, 0]),
                          ("semi_axis_2_t", res.semi_axes[1, 1]), ("peak_0", res.peak_pressure[0]),
                          ("strain_t", res.strain[1])):
            assert r[name] == pytest.approx(ref, rel=1e-10), name
        assert [f["name"] for f in js["findings"]] == [f.name for f in res.validity]
        for f, ref in zip(js["findings"], res.validity, strict=True):
            assert f["value"] == pytest.approx(ref.value, rel=1e-10)
        checked += 1
    assert checked >= 20


@pytest.mark.parametrize("change, words", [({"R12": 0.0}, "R1 of bone 2 = 0"),
                                           ({"R12": -30.0}, "first direction (A <= 0)"),
                                           ({"R21": 21.0, "R22": -21.0}, "second direction (B <= 0)")])
def test_physical_closed_form_says_where_the_model_ends(change, words):
    values = {k: v[0] for k, v in explorers.SLIDERS["physical"].items()} | change
    assert words in explorers.physical_values(**values)["invalid"]
    with pytest.raises(ValueError):
        _physical_reference(values)


def test_physical_javascript_is_the_sympy_formulas():
    """Every definition and check of symbolic.physical_zero_order appears in the browser's code as sympy prints it."""
    import sympy as sp

    code = explorers.physical_code()
    d = symbolic.physical_zero_order()
    for name, expr in d["steps"].items():
        assert f"const {name} = {sp.jscode(expr)};" in code
    for condition, _ in d["checks"]:
        assert sp.jscode(condition) in code


def test_explorer_data_budget(stored, zero_tables):
    """The issue's budget: at most 5 MB of precomputed data an explorer (measured 0.21, 2.67 and 0.02 MB; the first
    order's with its differences from zero order)."""
    sizes = {name: build().size for name, build in (("zero-order", lambda: explorers.zero_order_static(zero_tables)),
                                                     ("first-order", lambda: explorers.first_order_static(stored)),
                                                     ("physical", explorers.physical_static))}
    assert all(size < 5e6 for size in sizes.values()), sizes


def test_static_explorers_are_deterministic():
    """Two fresh interpreters write the same fragment (the notebooks store it; nbval ignores it, so this checks it)."""
    code = "from cartilage.site import explorers; print(explorers.zero_order_static()._repr_html_())"
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
            for _ in range(2)]
    assert runs[0] == runs[1]
    item = json.loads(runs[0].split('id="explorer-zero-order-item">')[1].split("</script>")[0].replace("<\\/", "</"))
    assert item["target_id"] == "explorer-zero-order"


@functools.cache
def _physical_P() -> str:
    """The physical explorer's stored first-order views as its JavaScript gets them (static.physical_data), JSON."""
    from cartilage.site.explorers import static

    data = static.physical_data(explorers.load_physical_first_order())
    return json.dumps({k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in data.items()})


def _run_physical_js(settings, kinematics="none", probes=()):
    """The physical explorer's whole callback (prelude, sympy's formulas, js/physical.js), run by Node.js at slider
    settings with the tangential reading ``kinematics``: what its text says, the numbers evaluate() returns, the
    first-order contour it draws and, for each (e1, e2, eps_hat) of ``probes``, what its firstOrder() looks up."""
    import tempfile

    from cartilage.site.explorers import static

    code = static._js("prelude") + static.physical_code() + static._js("physical")
    sliders = json.dumps({k: {"value": v} for k, v in settings.items()})
    script = [f"const P = {_physical_P()};",
              f"const controls = new Map(Object.entries({sliders}));",
              f"controls.set('kinematics', {{active: {physical.KINEMATICS.index(kinematics)}}});",
              f"const kinematics = {json.dumps(list(physical.KINEMATICS))};",
              "const zone = {}, zone0 = {}, zone1 = {}, div = {text: ''}; let probed = [];",
              "(function () {", code, f"probed = {json.dumps(list(probes))}.map(p => firstOrder(...p));", "})();",
              "console.log(JSON.stringify({text: div.text, zone1: zone1.data, probed: probed, r: (function () {",
              static._js("prelude"), static.physical_code(), "return evaluate(); })()}));"]
    with tempfile.NamedTemporaryFile("w", suffix=".js", delete=False) as f:  # the views are too long for a command
        f.write("\n".join(script))
    try:
        out = subprocess.run([NODE, f.name], capture_output=True, text=True, check=True).stdout
    finally:
        os.remove(f.name)
    return json.loads(out)


def _first_order_settings(n, rng):
    """(e1, e2, eps_hat) drawn uniformly over the physical explorer's first-order table."""
    g = explorers.PHYSICAL_FIRST_ORDER_GRID
    return [tuple(float(rng.uniform(g[k][0], g[k][-1])) for k in ("e1", "e2", "eps_hat")) for _ in range(n)]


def test_physical_first_order_views_against_first_order_solve():
    """The physical explorer's first-order view (tables.physical_first_order_view: trilinear between the eight table
    points around the setting) against cartilage.first_order.solve at that setting, at 200 seeded settings over the
    whole table: no view where the first order fails (a view needs all eight points to hold); where there is one,
    the ratios to zero order within 10 times the largest error measured over 300 other seeded settings: approach
    8.8e-4, peak 6.7e-4, semi-axis along x1 2.3e-4, along x2 1.0e-2 (near the edge of the first order's range, where
    the ratios turn fast), and the estimate 7.5e-4 (absolute). About a sixth of the settings where the first order
    holds have no view: a table point next to them fails."""
    from cartilage import first_order as fo
    from cartilage import zero_order

    tables = explorers.load_physical_first_order()
    bound = {"delta": 8.8e-3, "peak": 6.7e-3, "axis_1": 2.3e-3, "axis_2": 0.1}
    shown = 0
    for e1, e2, eps in _first_order_settings(200, np.random.default_rng(20261225)):
        view = explorers.physical_first_order_view(tables, e1, e2, eps)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", fo.AccuracyWarning)
                sol = fo.solve(ContactModel(e1, e2, 1.0, 1.0, eps), StepLoad(1.0), [0.0])
        except (fo.ValidityError, fo.ConvergenceError):
            assert view["status"] not in ("valid", "doubtful"), (e1, e2, eps)
            continue
        if view["status"] not in ("valid", "doubtful"):
            assert view["text"], (e1, e2, eps)
            continue
        zero = zero_order.solve(ContactModel(e1, 1.0, 1.0, 1.0), StepLoad(1.0), [0.0])
        axes = sol.semi_axes()[0]
        exact = {"delta": sol.delta[0] / zero.delta[0], "peak": sol.peak[0] / zero.peak[0],
                 "axis_1": axes[0] / zero.b[0], "axis_2": axes[1] * zero.beta[0] / zero.b[0]}
        for name, value in exact.items():
            assert view[name] == pytest.approx(value, rel=bound[name]), (name, e1, e2, eps)
        assert view["estimate"] == pytest.approx(sol.error_estimate[0], abs=7.5e-3)
        assert view["status"] == ("doubtful" if view["estimate"] > fo.ACCURACY_WARN else "valid")
        shown += 1
    assert shown >= 60  # measured 141 of 300: the comparison is not vacuous


def test_physical_first_order_scales_to_the_joint():
    """The explorer multiplies the stored dimensionless ratios by its zero order: the first order at t = 0 depends
    on e1, e2 and eps_hat alone, and its lengths scale as the joint's (F/mu)^(1/6). physical.solve at order 1 for three
    presets in every reading (a step load of the preset's force) against the view (bound: 10 times the table's error
    above, 1e-2 in the approach)."""
    from cartilage.studies import presets

    tables = explorers.load_physical_first_order()
    for name in ("knee, standing", "ankle, standing", "hip, standing"):
        joint, load, *_ = presets.PRESETS[name]
        step = StepLoad(load.F0)
        zero = physical.solve(joint, step, [0.0], order=0)
        for reading in presets.READINGS:
            model, _ = joint.model(step, kinematics=reading)
            view = explorers.physical_first_order_view(tables, model.e1, model.e2, model.eps)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                first = physical.solve(joint, step, [0.0], order=1, kinematics=reading)
            assert view["delta"] == pytest.approx(first.approach[0] / zero.approach[0], rel=1e-2), (name, reading)
            assert view["peak"] == pytest.approx(first.peak_pressure[0] / zero.peak_pressure[0], rel=1e-2)
            for n in (0, 1):
                assert view[f"axis_{n + 1}"] == pytest.approx(first.semi_axes[0, n] / zero.semi_axes[0, n], rel=1e-2)


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the explorer's JavaScript is not run")
def test_the_physical_javascript_looks_up_what_python_does():
    """js/physical.js's firstOrder() at 40 seeded settings against tables.physical_first_order_view on the same
    single-precision views as the browser gets (both interpolate in double precision, corner by corner in the same
    order: 1e-9 relative), the same status, and the same message where there is no view."""
    tables = {k: (v.astype(np.float32) if isinstance(v, np.ndarray) and v.dtype == np.float64 else v)
              for k, v in explorers.load_physical_first_order().items()}
    probes = _first_order_settings(40, np.random.default_rng(2612))
    js = _run_physical_js({k: v[0] for k, v in explorers.SLIDERS["physical"].items()}, "as printed", probes)
    views = 0
    for probe, shown in zip(probes, js["probed"], strict=True):
        view = explorers.physical_first_order_view(tables, *probe)
        assert shown["status"] == view["status"], probe
        if "text" in view:
            assert shown["text"] == view["text"]
            continue
        for name in explorers.PHYSICAL_SCALARS:
            assert shown[name] == pytest.approx(view[name], rel=1e-9, abs=1e-12), (name, probe)
        np.testing.assert_allclose(shown["R"], view["R"], rtol=1e-9)
        views += 1
    assert views >= 10


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the explorer's JavaScript is not run")
@pytest.mark.parametrize("kinematics", physical.KINEMATICS)
def test_the_physical_explorer_draws_the_reading(kinematics):
    """Each reading button changes what is drawn: at the knee (the sliders' defaults) the first-order zone at t = 0
    is drawn for every reading with a term, its semi-axes those of physical.solve at order 1 (1e-2, as above) and
    none for "none"; the text gives the first order's approach."""
    values = {k: v[0] for k, v in explorers.SLIDERS["physical"].items()}
    js = _run_physical_js(values, kinematics)
    if kinematics == "none":
        assert js["zone1"] == {"x": [], "y": []} and "the zero order (no tangential term)" in js["text"]
        return
    joint, _, _ = _physical_reference(values)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        first = physical.solve(joint, StepLoad(values["F"]), [0.0], order=1, kinematics=kinematics)
    x, y = np.asarray(js["zone1"]["x"]), np.asarray(js["zone1"]["y"])
    assert x.size > 0, js["text"]
    assert np.max(x) == pytest.approx(1e3 * first.semi_axes[0, 0], rel=1e-2)
    assert np.max(y) == pytest.approx(1e3 * first.semi_axes[0, 1], rel=1e-2)
    approach = float(re.search(r"first order at t = 0</b> \(dotted\): approach (\d+) \u03bcm", js["text"]).group(1))
    assert approach == pytest.approx(1e6 * first.approach[0], rel=1e-2, abs=0.5)


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the explorer's JavaScript is not run")
@pytest.mark.parametrize("kinematics", physical.KINEMATICS)
def test_physical_explorer_shows_each_tangential_reading(kinematics):
    """The tangential weight the physical explorer shows for each reading is physical.Joint.eps_hat's (1e-10
    relative), with its sign in words, at 12 random slider settings (seeded here: the same ones whatever ran before)."""
    shown = 0
    for values in _random_settings(12, np.random.default_rng(20261217)):
        try:
            joint, _, _ = _physical_reference(values)
        except ValueError:
            continue
        js = _run_physical_js(values, kinematics)
        eps, e2 = joint.tangential_term(kinematics)
        assert f"reading \u201c{kinematics}\u201d" in js["text"]
        if e2 is None:
            assert "not of the paper's form in this reading" in js["text"]
            continue
        w = joint.eps_hat(values["F"], kinematics)
        # a weight that rounds to zero prints "-0.000" on either side when it is negative
        shown_text = js["text"].replace("-0.000", "0.000")
        assert f"ε̂ = {w:.3f} (".replace("-0.000", "0.000") in shown_text, (values, js["text"])
        words = "zero: no tangential term" if w == 0 else ("positive" if w > 0 else "negative")
        assert words in js["text"]
        if kinematics == "consistent":
            assert js["r"]["eps_hat_consistent"] == pytest.approx(w, rel=1e-10)
        shown += 1
    assert shown >= 3


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the explorer's JavaScript is not run")
@pytest.mark.parametrize("change, limit", [({"h1": 0.5, "h2": 0.5, "mu1": 0.05, "mu2": 0.05, "F": 3000.0}, "strain"),
                                           ({"R11": 10.0, "R21": 10.0, "R12": 10.0, "R22": 10.0, "mu1": 0.05,
                                             "mu2": 0.05, "h1": 5.0, "h2": 5.0, "F": 3000.0}, "zone_over_radius")])
def test_physical_explorer_warns_in_words(change, limit):
    """A large strain, or a zone wider than the bones' radii, makes the explorer say "Outside the model" with the
    limit's own words (physical.LIMITS), as physical.solve finds it."""
    values = {k: v[0] for k, v in explorers.SLIDERS["physical"].items()} | change
    _, res, _ = _physical_reference(values)
    assert limit in [f.name for f in res.validity]
    text = _run_physical_js(values)["text"]
    what = next(L.what for L in physical.LIMITS if L.name == limit)
    assert "Outside the model" in text and what in text, text
    print(limit, [f"{f.name} = {f.value:.2f}" for f in res.validity])


@pytest.mark.skipif(NODE is None and not os.environ.get("REQUIRE_NODE"),
                    reason="node (Node.js) is not installed: the explorer's JavaScript is not run")
def test_the_zero_order_javascript_shows_what_zero_order_solve_computes(zero_tables, tmp_path):
    """The zero-order explorer's callback (prelude and js/zero-order.js, as the browser runs it) at 25 seeded random
    settings of its grid, with stand-ins for the Bokeh objects it draws into: the semi-axes it draws, the centre
    pressure of its profile and the approach its text prints, against zero_order.solve with mu and F of the grid.
    The tables are single precision (1e-7) and the text prints 4 digits (5e-4): bounds 1e-5 and 1e-3. A wrong formula
    in the JavaScript (the approach with b1 for b1^2) fails here."""
    from cartilage.site.explorers import static

    g = explorers.ZERO_ORDER_GRID
    data = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in static.zero_order_data(zero_tables).items()}
    rng = np.random.default_rng(2512)
    settings = [(float(rng.choice(g["e1"])), float(rng.choice(g["chi"])), int(rng.integers(len(g["load"]))),
                 float(rng.choice(g["t"][1:]))) for _ in range(25)]
    script = [f"const T = {json.dumps(data)};", "const palette = new Array(16).fill('#000');", "const out = [];"]
    for e1, chi, load, t in settings:
        controls = {"e1": {"value": e1}, "chi": {"value": chi}, "t": {"value": t}, "load": {"active": load}}
        script.append("{ const zone = {}, zone0 = {}, prof = {}, map = {}, mapper = {}, frame = {}, div = {text: ''};"
                      " const prange = {x: {}, y: {}};"
                      f" const controls = new Map(Object.entries({json.dumps(controls)}));"
                      f" (function () {{ {static._js('prelude')} {static._js('zero-order')} }})();"
                      " out.push({b: Math.max(...zone.data.x), b2: Math.max(...zone.data.y), p: prof.data.p,"
                      " text: div.text}); }")
    script.append("console.log(JSON.stringify(out));")
    (tmp_path / "zero-order.js").write_text("\n".join(script))  # the tables are too long for a command line
    shown = json.loads(subprocess.run([NODE, str(tmp_path / "zero-order.js")], capture_output=True, text=True,
                                      check=True).stdout)
    for (e1, chi, load, t), js in zip(settings, shown, strict=True):
        history = StepLoad(1.0) if g["load"][load] == "step" else RampLoad(0.5, t_hold=2.0)  # the grid's two loads
        sol = zero_order.solve(ContactModel(e1, 0.8, g["mu"], chi), history, [t])
        b, beta = sol.b[0], float(sol.beta[0])
        approach = float(re.search(r"approach δ⁽⁰⁾ = ([0-9.e+-]+);", js["text"]).group(1))
        assert abs(js["b"] / b - 1) < 1e-5 and abs(js["b2"] / (b / beta) - 1) < 1e-5, (e1, chi, load, t)
        assert abs(max(js["p"]) / float(sol.pressure(0.0, 0.0)[0]) - 1) < 1e-5, (e1, chi, load, t)
        assert abs(approach / sol.delta[0] - 1) < 1e-3, (e1, chi, load, t, approach, sol.delta[0])
