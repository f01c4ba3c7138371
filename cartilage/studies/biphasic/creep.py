"""The contact cases of the biphasic peer beside the thin-layer zero order: two identical layers, two unequal
layers, a step force and a ramp (the stored data set ``biphasic-cases``).

Each case is two layers pressed together (:func:`.two_layer.two_layers`): layer 1 has h = mu_s = k = 1 (the units),
layer 2 is given in these units. The thin-layer reference is :func:`cartilage.physical.solve` (order 0) of the same
joint: layer 1 is (1 mm, 0.5 MPa, 1e-15 m^4/(N s)), layer 2 scaled from it, the bones of radii R_1 = 3R/2 and
R_2 = 3R (1/R_1 + 1/R_2 = 1/R, bones of different radii; at zero order only R counts, and so in the FE, whose layers
are flat: their curvature h/R is below 2e-3). Every case runs with both surface conditions: ``free-draining`` (the
joint's: outside the contact zone the surfaces drain to p = 0) and ``sealed`` (the thin-layer model's own: no flux
leaves the zone; its zero-order pressure has zero slope at the edge). The times are over each case's creep time
T_c = 1/chi with the library's chi = m (h1 k1 + h2 k2).
"""

from __future__ import annotations

import math
import time
import warnings

import numpy as np

from ... import store

__all__ = ["LAYER2", "CASES", "H_OVER_A", "TIMES", "SETTINGS", "thin_layer", "run", "compute", "save", "load",
           "DATASET", "FILES", "zero_order_case", "within", "summary", "symmetry_check", "printed_sum", "select",
           "record", "profile_change"]

FILES = ("biphasic-cases.csv", "biphasic-cases.json")
#: layer 2 of the unequal case over layer 1: half as thick, twice as stiff, half as permeable
#: (library chi = 3.53, printed sum 15, in units of mu_1 k_1 / h_1^2: a factor 4.25 apart)
LAYER2 = (0.5, 2.0, 0.5)
#: name: (layer 2 (h, mu_s, k), ramp time over T_c (0: a step force))
CASES = {"identical": ((1.0, 1.0, 1.0), 0.0), "unequal": (LAYER2, 0.0), "identical, ramp": ((1.0, 1.0, 1.0), 1.0),
         "unequal, ramp": (LAYER2, 1.0)}
H_OVER_A = (0.05, 0.15)
#: the ramps run at the thicker h/a only (a fifth of the cost of 0.05)
RAMP_H_OVER_A = 0.15
#: every stored run: (case, h/a, free-draining?), in the order of the stored file
RUNS = [(c, h, d) for c in CASES for h in H_OVER_A for d in (True, False)
        if CASES[c][1] == 0 or h == RAMP_H_OVER_A]
#: the reported times, over T_c
TIMES = (0.0, 0.1, 0.5, 1.0, 3.0)
#: the discretisation of every run: the one-layer runs' settings, with the lateral element set over h1 (not over a:
#: the flow beside the contact edge has the layer's thickness as its length, so nr grows as h/a falls):
#: ``element`` = 0.09 gives nr = 122 at h/a = 0.15 and 364 at 0.05 (the lateral ladder of the one-layer checks)
SETTINGS = {"nz": 4, "element": 0.09, "steps": 24, "first": 1e-4, "strain": 0.02, "penalty": 300.0,
            "scheme": "be", "max_switch": 10}
_H, _MU, _K = 1e-3, 5e5, 1e-15  # layer 1 in SI for the thin-layer reference


def zero_order_case(case: str, h_over_a: float, strain: float = SETTINGS["strain"]) -> dict:
    """The FE's force, radius and rates for a case (:func:`.two_layer.zero_order`; no NGSolve needed)."""
    from .scales import zero_order

    return zero_order(CASES[case][0], h_over_a, strain)


def thin_layer(layer2, h_over_a, times_over_Tc, ramp_over_Tc=0.0, strain=SETTINGS["strain"], r=None) -> dict:
    """The zero order of the case in the FE's units (lengths over h1, pressures over mu_1, time over h1^2/(mu_1 k_1))
    at ``times_over_Tc``: approach, contact radius, centre pressure; with chi and the printed sum; and, at radii
    ``r`` (over h1), the contact pressure ``profile[time, r]`` (``P_0_fin2``: P = K^-1(eta0 Q^2))."""
    from ... import physical
    from ...loads import RampLoad, StepLoad
    from .scales import zero_order

    z0 = zero_order(layer2, h_over_a, strain)
    h2, mu2, k2 = layer2
    layers = (physical.Layer(thickness=_H, shear_modulus=_MU, permeability=_K),
              physical.Layer(thickness=h2 * _H, shear_modulus=mu2 * _MU, permeability=k2 * _K))
    R = z0["R"] * _H
    with warnings.catch_warnings():
        # the FE's geometry is the thin-layer limit (R / h1 in the thousands, R of metres for h1 = 1 mm), beyond
        # any joint on purpose: physical's unit-mistake warnings do not apply to it
        warnings.simplefilter("ignore", physical.UnitWarning)
        joint = physical.Joint(layers=layers, radii=((1.5 * R, 1.5 * R), (3.0 * R, 3.0 * R)))
    force = z0["F"] * _MU * _H**2
    t = np.asarray(times_over_Tc, float) / joint.chi
    load = StepLoad(force) if ramp_over_Tc == 0 else RampLoad(force * joint.chi / ramp_over_Tc,
                                                              ramp_over_Tc / joint.chi)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # h/b = 0.15 is beyond the model's stated limit: that is the point
        sol = physical.solve(joint, load, np.maximum(t, 1e-12), order=0)
    unit_t = _H**2 / (_MU * _K)
    profile = None
    if r is not None:
        sc = sol.scales
        x = np.asarray(r, float) * _H / sc.length
        profile = sol.solution.pressure(x, 0.0 * x, np.maximum(t, 1e-12) / sc.time) * sc.pressure / _MU
    return {"profile": profile, "delta": sol.approach / _H, "a": sol.semi_axes[:, 0] / _H,
            "p0": sol.peak_pressure / _MU, "chi": joint.chi * unit_t, "chi_printed": joint.chi_printed * unit_t,
            "F": z0["F"], "R": z0["R"],
            "a0": z0["a0"]}


def run(case: str, h_over_a: float, drain: bool, settings=None, progress=None):
    """One FE run beside its zero order: rows at TIMES, and the run's record (creep rate, profiles, counts)."""
    from . import creep_time
    from .scales import zero_order
    from .two_layer import two_layers

    layer2, ramp = CASES[case]
    s = dict(SETTINGS)
    s.update(settings or {})
    Tc = 1.0 / zero_order(layer2, h_over_a, s["strain"])["chi"]
    tc = np.asarray(TIMES)
    reported = tc if ramp == 0 else tc[tc > 0]
    z0 = zero_order(layer2, h_over_a, s["strain"])
    a_max = z0["a0"] * (1.0 + z0["chi"] * 3.0 * Tc) ** (1.0 / 6.0)  # the zero-order radius at 3 T_c
    run_settings = {k: v for k, v in s.items() if k != "element"}
    run_settings["nr"] = s["nr"] = int(math.ceil(1.3 * a_max / s["element"]))
    start = time.perf_counter()
    fe = two_layers(h_over_a, reported * Tc, layer2=layer2, drain=drain, ramp=ramp * Tc, progress=progress,
                    **run_settings)
    seconds = time.perf_counter() - start
    thin = thin_layer(layer2, h_over_a, reported, ramp, s["strain"])
    rows = []
    H_A, a0 = 2.0, thin["a0"]  # lambda_s = 0: H_A = 2 mu_s; the lateral drainage time a0^2 / (H_A k) of layer 1
    for i, t in enumerate(reported):
        rows.append({"case": case, "h_over_a": h_over_a, "top": "free-draining" if drain else "sealed",
                     "t_over_Tc": t, "t_over_drainage": t * Tc / (a0**2 / H_A), "delta_fe": fe["delta"][i],
                     "delta_thin": thin["delta"][i], "a_fe": fe["a"][i], "a_thin": thin["a"][i],
                     "p0_fe": fe["p0"][i], "p0_thin": thin["p0"][i], "force_check": fe["force"][i],
                     "ramp_over_Tc": ramp, "h2": layer2[0], "mu2": layer2[1], "k2": layer2[2], **s})
    record = {"case": case, "h_over_a": h_over_a, "top": rows[0]["top"], "chi_library": thin["chi"],
              "chi_printed": thin["chi_printed"], "time_s": round(seconds, 1), "unsettled_steps": fe["unsettled"],
              "dofs": fe["dofs"], "F": fe["F"], "R": fe["R"], "t_over_Tc": list(reported),
              "r_profile": fe["r_profile"].tolist(), "profiles": fe["profile"].tolist(),
              "history": {k: v.tolist() for k, v in fe["history"].items()}}
    if ramp == 0:
        hist = fe["history"]
        keep = hist["t"] <= 3.0 * Tc * (1 + 1e-9)
        record.update(creep_time(hist["t"][keep] / Tc, hist["delta"][keep], start=0.1))  # rates in units of 1/T_c
    return rows, record


def symmetry_check(h_over_a=0.15, nr=60) -> dict:
    """Two identical layers (this module's solver) against one layer pressed by a rigid impermeable frictionless
    plane-symmetric body (:func:`.solver.contact`, validated) with twice the radius: by the mid-plane's symmetry the
    same problem, the approach twice the one layer's. Sealed surfaces, ``nr`` lateral elements, TIMES; returns the
    largest relative differences of the approach and of the contact radius."""
    from .scales import zero_order
    from .solver import contact
    from .two_layer import two_layers

    s = {k: v for k, v in SETTINGS.items() if k not in ("element",)}
    s["nr"] = nr
    t = np.asarray(TIMES) / zero_order((1.0, 1.0, 1.0), h_over_a, s["strain"])["chi"]
    two = two_layers(h_over_a, t, drain=False, **s)
    one = contact(h_over_a, t, drain_top=False, **{k: v for k, v in s.items() if k != "strain"},
                  strain=s["strain"])
    return {"h_over_a": h_over_a, "nr": nr, "delta": float(np.max(np.abs(two["delta"] / (2 * one["delta"]) - 1))),
            "a": float(np.max(np.abs(two["a"] / one["a"] - 1)))}


def within(rows, quantity="delta", tolerance=0.05):
    """The largest reported t / T_c up to which the zero order's ``quantity`` (``delta``, ``a`` or ``p0``) is within
    ``tolerance`` of the FE's at every reported time (rows of one run); -1 if it is not at the first."""
    good = -1.0
    for r in sorted(rows, key=lambda r: r["t_over_Tc"]):
        if abs(r[f"{quantity}_thin"] / r[f"{quantity}_fe"] - 1) > tolerance:
            break
        good = r["t_over_Tc"]
    return good


def summary(rows, records) -> dict:
    """What the chapter cites, for every run (case, h/a, surface): the largest error of the zero order's approach,
    contact radius and centre pressure over the reported times, the time range within 5 % (:func:`within`), and for
    step forces the creep rate fitted to the FE approach over 0 <= t <= 3 T_c in units of the library's chi (1 is
    the library's chi, ``printed`` the printed sum over it)."""
    out = []
    for rec in records["runs"]:
        sel = select(rows, rec["case"], rec["h_over_a"], rec["top"])
        entry = {"case": rec["case"], "h_over_a": rec["h_over_a"], "top": rec["top"],
                 "printed": rec["chi_printed"] / rec["chi_library"], "rate": rec.get("chi_fit"),
                 "t_double": rec.get("t_double")}
        for q in ("delta", "a", "p0"):
            entry[f"{q}_error"] = max(abs(r[f"{q}_thin"] / r[f"{q}_fe"] - 1) for r in sel)
            entry[f"{q}_within"] = within(sel, q)
        out.append(entry)
    return {"runs": out, "symmetry": records.get("symmetry")}


def compute(progress=print, only=None):
    """Every case at both h/a with both surfaces (``only``: a list of (case, h_over_a, drain) to run instead)."""
    progress = progress or (lambda text: None)
    start = time.perf_counter()
    todo = only or RUNS
    rows, records = [], []
    symmetry = symmetry_check() if only is None else None
    progress(f"symmetry check: {symmetry}")
    for n, (case, hoa, drain) in enumerate(todo, 1):
        r, rec = run(case, hoa, drain)
        rows.extend(r)
        records.append(rec)
        progress(f"[{n}/{len(todo)}] {case}, h/a = {hoa}, {rec['top']}: {rec['time_s']} s")
    from importlib.metadata import version

    return rows, {"provenance": store.provenance("biphasic-cases", {"settings": SETTINGS, "cases": CASES}),
                  "library": f"NGSolve {version('ngsolve')}", "runs": records, "symmetry": symmetry,
                  "time_s": round(time.perf_counter() - start, 1)}


def save(data, folder=None) -> None:
    rows, records = data
    store.write_csv(store.path(FILES[0], folder), rows)
    store.write_json(store.path(FILES[1], folder), records, default=float)


def load(folder=None):
    """(rows, records)."""
    return (store.read_csv("biphasic-cases", FILES[0], folder),
            store.read_json("biphasic-cases", FILES[1], folder, keys=("runs",)))


def _available():
    from . import available

    return available()


DATASET = store.register(store.Dataset(
    "biphasic-cases", FILES, compute, save, load,
    "two biphasic layers in contact (identical, unequal; step force and ramp) against the thin-layer zero order",
    "about an hour and a quarter (one core)", requires="requirements-fe.txt (NGSolve; make fe-data installs it)",
    available=_available))


def printed_sum(record, t_over_Tc) -> dict:
    """The zero order of a step force with the paper's printed rate in place of chi: a^6 and delta^3 grow as
    1 + chi_printed t (the closed form ``b0^6 = 48 K F / (pi A m)``), returned over their values at t = 0+."""
    rate = record["chi_printed"] / record["chi_library"]
    t = np.asarray(t_over_Tc, float)
    return {"delta": (1 + rate * t) ** (1 / 3), "a": (1 + rate * t) ** (1 / 6)}


def select(rows, case, h_over_a, top):
    """The stored rows of one run, in time order."""
    return sorted((r for r in rows if r["case"] == case and r["h_over_a"] == h_over_a and r["top"] == top),
                  key=lambda r: r["t_over_Tc"])


def record(records, case, h_over_a, top):
    """The stored record of one run."""
    return next(r for r in records["runs"] if r["case"] == case and r["h_over_a"] == h_over_a and r["top"] == top)


def profile_change(records, case="identical", h_over_a=0.05, rim=0.9) -> dict:
    """The redistribution of the contact pressure between t = 0+ and 3 T_c, for the FE runs and the zero order:
    the centre pressure at 3 T_c over its value at 0+, and the pressure at r = ``rim`` a0 at 0+ and at 3 T_c, over
    the centre pressure at 0+ (a0 the zero-order radius at 0+)."""
    layer2, ramp = CASES[case]
    out = {}
    for top in ("free-draining", "sealed"):
        rec = record(records, case, h_over_a, top)
        r = np.asarray(rec["r_profile"]) / (1.0 / h_over_a)
        i0, i3 = rec["t_over_Tc"].index(0.0), rec["t_over_Tc"].index(3.0)
        p0, p3 = np.asarray(rec["profiles"][i0]), np.asarray(rec["profiles"][i3])
        out[f"FE, {top}"] = {"centre": p3[0] / p0[0], "rim_0": float(np.interp(rim, r, p0)) / p0[0],
                             "rim_3": float(np.interp(rim, r, p3)) / p0[0]}
    thin = thin_layer(layer2, h_over_a, [0.0, 3.0], ramp, r=[0.0, rim / h_over_a])
    (c0, q0), (c3, q3) = thin["profile"]
    out["zero order"] = {"centre": c3 / c0, "rim_0": q0 / c0, "rim_3": q3 / c0}
    return out
