"""Asymptotics against numerics: the runs behind the verification chapter, their storage and their errors.

For each gap shape (e1, e2), load history and eps, the numerical reference (:mod:`cartilage.reference`)
is solved at eps and at eps = 0 on the same grid and time steps, and the zero- and first-order
approximations on the same times. Errors are measured on increments,

    zero order:  e0 = | q_ref(eps) - q_ref(0) |
    first order: e1 = | (q_1(eps) - q_0) - (q_ref(eps) - q_ref(0)) |

(both relative to q_ref(0)), so that the reference's discretisation error, nearly the same at eps and
at 0, cancels: what remains is the error of the asymptotics. The quantities are the approach delta,
the contact area, the peak pressure P(0, t) and the shape of the pressure distribution,
``sqrt(iint x2^2 P / iint x1^2 P)`` (1/beta0 at zero order), each over time.

The runs take about a minute, so the chapter loads them from ``book/data/verification.npz``
(inputs in ``book/data/verification.json``): the data set "verification" of :mod:`cartilage.store`. Regenerate
with::

    python -m cartilage data verification
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import cases, first_order, reference, store, zero_order
from ..model import ContactModel

__all__ = ["CASES", "LOADS", "EPS", "QUANTITIES", "SETTINGS", "run", "run_case", "save", "load", "errors", "slope",
           "DATASET"]

CASES = {"e1=0.6, e2=0.8": (0.6, 0.8), "e1=1, e2=1": (1.0, 1.0), "e1=0.3, e2=1": (0.3, 1.0)}
LOADS = {"step": cases.STEP, "ramp": cases.RAMP}
EPS = (0.01, 0.02, 0.04, 0.08)
QUANTITIES = ("delta", "area", "peak", "aspect")
#: mu, chi, the time grid of the reference, its resolution, and the first order's finer time grid
SETTINGS = {"mu": 2.0, "chi": 1.0, "t_max": 4.0, "steps": 40, "nodes": 48, "first_order_refine": 10}


def _times(settings):
    return np.linspace(0.0, settings["t_max"], settings["steps"] + 1)


def run_case(e1, e2, load, eps, settings=SETTINGS):
    """Reference and first-order quantities over time for one (e1, e2, load, eps): dict of arrays."""
    t = _times(settings)
    model = ContactModel(e1, e2, settings["mu"], settings["chi"], eps)
    ref = reference.solve(model, load, t, nodes=settings["nodes"])
    out = {"ref_" + q: v for q, v in zip(QUANTITIES, (ref.delta, ref.area, ref.peak, ref.aspect), strict=True)}
    x1, x2 = (v.ravel() for v in ref.grid.mesh())  # the asymptotic pressures on the reference's nodes
    if eps == 0.0:
        z = zero_order.solve(model, load, t)
        values = (z.delta, z.area, z.pressure(0.0, 0.0), reference.pressure_aspect(z.pressure(x1, x2), ref.grid))
    else:
        fine = np.linspace(0.0, settings["t_max"], settings["steps"] * settings["first_order_refine"] + 1)
        every = settings["first_order_refine"]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # the accuracy warning: recorded below instead
            f = first_order.solve(model, load, fine)
        values = (f.delta[::every], f.area[::every], f.pressure(0.0, 0.0, t=t),
                  reference.pressure_aspect(f.pressure(x1, x2, t=t), ref.grid))
        out["perturbation"] = f.perturbation[::every]
    out.update({"asym_" + q: v for q, v in zip(QUANTITIES, values, strict=True)})
    return out


def run(settings=SETTINGS, cases=CASES, loads=LOADS, eps=EPS, progress=None):
    """All runs: {"<case>|<load>|<eps>": {quantity arrays}} plus the time grid under "t"."""
    data = {"t": _times(settings)}
    for case, (e1, e2) in cases.items():
        for name, load in loads.items():
            for e in (0.0, *eps):
                key = f"{case}|{name}|{e:g}"
                data[key] = run_case(e1, e2, load, e, settings)
                if progress:
                    progress(key)
    return data


def save(data, folder=None, settings=SETTINGS):
    """Write ``verification.npz`` and ``verification.json`` (the inputs and the command) into folder."""
    flat = {"t": data["t"]}
    for key, values in data.items():
        if key != "t":
            flat.update({f"{key}|{q}": v for q, v in values.items()})
    store.write_npz(store.path("verification.npz", folder), **flat)
    inputs = {"settings": settings, "cases": CASES, "loads": {k: repr(v) for k, v in LOADS.items()},
              "eps": list(EPS), "quantities": list(QUANTITIES), "command": store.command("verification"),
              "note": "errors are measured on increments over eps = 0; see cartilage/studies/verification.py"}
    store.write_json(store.path("verification.json", folder), inputs, indent=2)


def load(folder=None):
    """Read what :func:`save` wrote: (data, inputs)."""
    inputs = store.read_json("verification", "verification.json", folder, keys=("settings", "cases", "eps"))
    flat = store.read_npz("verification", "verification.npz", folder, keys=("t",))
    runs = [key for key in flat if key != "t"]
    if not runs or any(key.count("|") != 3 for key in runs):
        raise store.StoredDataError(store.path("verification.npz", folder), "verification",
                                    "its arrays are not named case|load|eps|quantity: it is another data set's file "
                                    "or of an older format")
    data = {"t": flat["t"]}
    for key in runs:
        run_key, quantity = key.rsplit("|", 1)
        data.setdefault(run_key, {})[quantity] = flat[key]
    return data, inputs


def errors(data, case, load_name, quantity, k, eps=EPS):
    """(eps, e0, e1) at time index k: zero- and first-order errors relative to the reference at eps = 0."""
    base = data[f"{case}|{load_name}|0"]
    ref0, asym0 = base["ref_" + quantity][k], base["asym_" + quantity][k]
    e0, e1 = [], []
    for e in eps:
        run_ = data[f"{case}|{load_name}|{e:g}"]
        increment = run_["ref_" + quantity][k] - ref0
        e0.append(abs(increment) / abs(ref0))
        e1.append(abs((run_["asym_" + quantity][k] - asym0) - increment) / abs(ref0))
    return np.array(eps), np.array(e0), np.array(e1)


def slope(eps, err):
    """Least-squares slope of log(err) against log(eps): the measured order."""
    return float(np.polyfit(np.log(eps), np.log(err), 1)[0])


DATASET = store.register(store.Dataset(
    "verification", ("verification.npz", "verification.json"), lambda progress=None: run(progress=progress),
    save, load, "asymptotics against the numerical reference (verification chapter)", "about a minute"))


# --------------------------------------------------------------------------- what the verification chapter cites

#: the instants the chapter reads the errors at: just after a step load, at its end, and after the ramp's hold
SERIES = (("step", 1), ("step", -1), ("ramp", 10), ("ramp", -1))


def error_ratios(data, quantity: str = "delta", series=SERIES, eps=EPS) -> list:
    """For each case and instant of ``series``: the slopes of the zero- and first-order errors in eps and the ratio
    e1/e0 at each eps (:func:`errors`, :func:`slope`). Rows of (case, load, time index, slope0, slope1, ratios)."""
    rows = []
    for case in CASES:
        for load, k in series:
            e, e0, e1 = errors(data, case, load, quantity, k, eps)
            rows.append((case, load, k, slope(e, e0), slope(e, e1), e1 / e0))
    return rows


def ratio_spans(data, quantities=("peak", "aspect", "area"), series=SERIES, eps=EPS) -> dict:
    """``{(quantity, load, k): (smallest e1/e0, largest e1/e0, largest e0)}`` over the cases; a case whose
    zero-order error is below 1e-12 (the circle keeps its shape: no eps-effect to measure) is left out."""
    out = {}
    for quantity in quantities:
        for load, k in series:
            ratios, e0_max = [], 0.0
            for case in CASES:
                _, e0, e1 = errors(data, case, load, quantity, k, eps)
                if e0.max() < 1e-12:
                    continue
                ratios.extend(e1 / e0)
                e0_max = max(e0_max, float(e0.max()))
            out[quantity, load, k] = (min(ratios), max(ratios), e0_max)
    return out


def identity_grid(nodes=(20, 40, 80), model=None, t=None) -> dict:
    """The identities on the numerical reference as the grid is refined (default: the identities chapter's case,
    eps = 0.1, 0 <= t <= 2): per node count, the residuals of ``delta01`` and ``rel1`` at the last time, and ``rel1``
    as the printed ``Psi_j`` would have it; ``limit``: that last one extrapolated to zero grid spacing (Richardson,
    the two finest grids, second order)."""
    from .. import identities

    model = cases.IDENTITIES if model is None else model
    t = np.linspace(0.0, 2.0, 11) if t is None else t
    rows = {}
    for n in nodes:
        r = reference.solve(model, cases.STEP, t, nodes=n)
        res, printed = identities.residuals(r), identities.residuals(r, psi_j="printed")
        rows[n] = {"delta01": res["delta01"][-1], "rel1": res["rel1"][-1], "rel1_printed": printed["rel1"][-1]}
    fine, finer = (rows[n]["rel1_printed"] for n in nodes[-2:])
    return {"rows": rows, "limit": (4 * finer - fine) / 3}


def eps_study(eps: float = 0.163, nodes: int = 80, coarse: int = 40, finest: int = 160, t_max: float = 10.0) -> dict:
    """How much a tangential term of the size eps changes the approach of the default case under the unit step,
    at t = 0 and t = t_max, in the numerical reference and at first order, with the reference's grid and time-step
    errors (the verification chapter's eps = 0.163: the first-order chapter's estimate of a 10 % change at loading).

    Returns relative changes (not per cent): ``reference`` and ``first`` (at t = 0 and t_max), ``grid`` (coarse
    against ``nodes``), ``finest`` (``finest`` nodes against ``nodes``, at t = 0), ``steps`` (20 against 10 time
    steps at ``coarse`` nodes), the first order's largest ``perturbation`` and its largest ``estimate`` of its error in
    the approach (``error_estimate``).
    """
    model, base = cases.default(eps=eps), cases.DEFAULT

    def change(n, t):
        r = reference.solve(model, cases.STEP, t, nodes=n)
        return r.delta[[0, -1]] / reference.solve(base, cases.STEP, t, grid=r.grid).delta[[0, -1]] - 1

    t10 = np.linspace(0.0, t_max, 11)
    ref, low = change(nodes, t10), change(coarse, t10)
    tf = np.linspace(0.0, t_max, 501)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", first_order.AccuracyWarning)  # reported below as the estimate
        first = first_order.solve(model, cases.STEP, tf)
    zero = zero_order.solve(base, cases.STEP, tf)
    return {"eps": eps, "reference": ref, "first": (first.delta / zero.delta - 1)[[0, -1]],
            "grid": np.abs(low - ref), "finest": abs(change(finest, [0.0])[0] - ref[0]),
            "steps": np.abs(change(coarse, np.linspace(0.0, t_max, 21)) - low),
            "perturbation": float(first.perturbation.max()), "estimate": float(first.error_estimate.max())}
