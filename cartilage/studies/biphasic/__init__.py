"""The time dependence of the thin-layer model against a linear biphasic finite-element peer (the chapter ``creep``).

The peer (NGSolve, optional: ``requirements-fe.txt``) solves the linear biphasic mixture with intrinsically
incompressible constituents, small strain, axisymmetric, Taylor-Hood P2-P1, backward Euler or variable-step BDF2:

* :mod:`.solver`: one layer (confined compression, and contact with a rigid impermeable frictionless paraboloid);
* :mod:`.two_layer`: two layers pressed together, pressure and flux continuous through the contact zone;
* :mod:`.scales`: the zero-order force and radius of a two-layer run (no NGSolve);
* :mod:`.exact`: the exact series of confined compression (Mow et al. 1980; no NGSolve);
* :mod:`.creep`: the contact cases (two identical layers, two unequal layers; a step force and a ramp; free-draining
  or sealed surfaces) beside the thin-layer zero order, the data set ``biphasic-cases``.

This module holds the data set ``biphasic``: the solver's validation on confined compression (creep under a step
stress, relaxation after a ramp; errors against the series and their convergence in time step and mesh), and the
one-layer contact runs at h/a in :data:`H_OVER_A` (one layer against a rigid plane: by the mid-plane's symmetry each
of two identical layers on equal spheres) with their checks (:data:`CHECKS`: the lateral ladder, the thickness, the
first step, the penalty, the time steps), which fix the lateral element of the cases (:func:`ladder`).

What it found, in numbers in the chapter (``tests/test_biphasic.py``): with the surfaces outside the zone sealed (the
thin-layer model's own assumption: its zero-order pressure has zero slope at the edge, so no fluid leaves the zone but
along the layers) the FE creeps at the library's chi = m (h1 k1 + h2 k2), not at the printed sum, for identical and
unequal layers; with the free-draining surfaces of a joint fluid also leaves through the surface beside the contact
edge and the layers creep faster than the model allows: a limit of the thin-layer model, not of the FE.

Units of the contact runs: h = 1, mu_s = 1, k = 1 (lambda_s = 0, drained Poisson ratio 0, H_A = 2); time in
h^2 / (mu_s k), so T_c = 1/chi = 1/3 for one layer. Units of the column runs: h = 1, H_A = 1, k = 1, time in
tau = h^2/(H_A k).
"""

from __future__ import annotations

import math
import time
import warnings

import numpy as np

from ... import store
from .. import missing
from . import exact

__all__ = ["available", "CREEP_TIMES", "RAMP_TIME", "H_OVER_A", "CONTACT_TIMES", "validation", "convergence",
           "CHECKS", "ladder", "contact_rows", "thin_layer", "creep_time", "compute", "save", "load", "DATASET",
           "FILES", "creep"]

FILES = ("biphasic-validation.csv", "biphasic-contact.csv", "biphasic-checks.json")
#: the times of the validation, over tau = h^2 / (H_A k)
CREEP_TIMES = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 3.0)
#: the ramp time of the relaxation test, over tau
RAMP_TIME = 0.5
#: the stored validation's discretisation: mesh (elements through the height) and time steps, BDF2
STORED = {"nz": 32, "steps": 240, "scheme": "bdf2", "first": 1e-6}
H_OVER_A = (0.05, 0.15)
#: the contact case's reported times, over T_c = 1/chi
CONTACT_TIMES = (0.0, 0.1, 0.5, 1.0, 3.0)
#: the contact runs' settings (solver.contact)
#: (the lateral resolution decides the creep: see the checks' ladder; 4 elements through the thickness suffice, 8 and
#: 16 change delta(t)/delta(0) by < 1 %)
CONTACT = {"nz": 4, "nr": 120, "steps": 24, "first": 1e-4, "strain": 0.02, "penalty": 300.0, "scheme": "be",
           "max_switch": 10}
#: the checks at h/a = 0.15, free-draining: the lateral ladder (nr = 30, 60, 240, 480 beside the stored 120: lateral
#: elements of 0.36, 0.18, 0.045, 0.023 h beside 0.09 h), the thickness (nz 8), the first step, the penalty, the steps
CHECKS = (("nr 30", {"nr": 30}), ("nr 60", {"nr": 60}), ("nr 60, first step 1e-6", {"nr": 60, "first": 1e-6}),
          ("nr 60, penalty x4", {"nr": 60, "penalty": 1200.0}), ("nr 240", {"nr": 240}),
          ("nr 240, nz 8", {"nr": 240, "nz": 8}), ("nr 480", {"nr": 480}), ("steps 48", {"steps": 48}))
CHI = 3.0  # 3 mu_s k / h^2 in the contact runs' units
#: the thin-layer model's own condition on the surface: no flux through the top anywhere (its zero-order pressure
#: has Q'(a) = 0 at the edge, so no fluid leaves the zone), against the free-draining top of the stored runs: the
#: same runs with the top sealed isolate the drainage through the free surface beside the contact edge
SEALED = {"drain_top": False}


def available() -> str:
    """"" when NGSolve can be imported, otherwise what to install."""
    reason = missing("ngsolve")
    return reason and f"{reason} (make fe-data does it)"


def validation(nz=None, steps=None, scheme=None, first=None) -> list:
    """The rows of the validation: creep (top displacement over its equilibrium), then relaxation after a ramp to
    u0 in RAMP_TIME (top stress over H_A u0 / h), each at CREEP_TIMES, FE beside the exact series."""
    from .solver import confined

    s = dict(STORED)
    s.update({k: v for k, v in (("nz", nz), ("steps", steps), ("scheme", scheme), ("first", first)) if v is not None})
    t = np.asarray(CREEP_TIMES)
    rows = []
    creep = confined("creep", t, nz=s["nz"], steps=s["steps"], scheme=s["scheme"], first=s["first"])
    for ti, fe, ex in zip(t, creep["fe"], exact.creep(t), strict=True):
        rows.append({"test": "creep", "t_over_tau": ti, "fe": fe, "exact": ex, "ramp_time_over_tau": 0.0,
                     "nz": s["nz"], "steps": s["steps"], "scheme": s["scheme"]})
    relax = confined("relaxation", t, nz=s["nz"], steps=s["steps"], scheme=s["scheme"], first=s["first"],
                     t0=RAMP_TIME)
    for ti, fe, ex in zip(t, relax["fe"], exact.ramp_relaxation(t, RAMP_TIME), strict=True):
        rows.append({"test": "relaxation-ramp", "t_over_tau": ti, "fe": fe, "exact": ex,
                     "ramp_time_over_tau": RAMP_TIME, "nz": s["nz"], "steps": s["steps"], "scheme": s["scheme"]})
    return rows


def _error(kind, nz, steps, scheme):
    from .solver import confined

    t = np.asarray(CREEP_TIMES)
    if kind == "creep":
        fe, ex = confined("creep", t, nz=nz, steps=steps, scheme=scheme, first=STORED["first"])["fe"], exact.creep(t)
    else:
        fe = confined("relaxation", t, nz=nz, steps=steps, scheme=scheme, first=STORED["first"], t0=RAMP_TIME)["fe"]
        ex = exact.ramp_relaxation(t, RAMP_TIME)
    return float(np.max(np.abs(fe - ex)))


def convergence(progress=None) -> dict:
    """The largest error over CREEP_TIMES (absolute, in units of the equilibrium value) against the time steps (at
    the finest mesh) and the mesh (at the most steps), for both schemes and both tests, with observed orders
    log2(e_coarse / e_fine) (the steps double, the elements double)."""
    out = {}
    for kind in ("creep", "relaxation-ramp"):
        for scheme in ("be", "bdf2"):
            steps = [30, 60, 120, 240]
            e_t = [_error(kind, 32, n, scheme) for n in steps]
            meshes = [4, 8, 16, 32]
            e_h = [_error(kind, nz, 960, scheme) for nz in meshes]
            out[f"{kind}/{scheme}"] = {
                "steps": steps, "error_vs_steps": e_t,
                "order_in_steps": [math.log2(a / b) for a, b in zip(e_t, e_t[1:], strict=False)],
                "nz": meshes, "error_vs_mesh": e_h,
                "order_in_mesh": [math.log2(a / b) for a, b in zip(e_h, e_h[1:], strict=False)]}
            if progress:
                progress(f"{kind}/{scheme}: steps {e_t}, mesh {e_h}")
    return out


def thin_layer(h_over_a: float, times_over_Tc, strain: float = CONTACT["strain"]) -> dict:
    """The zero-order thin-layer solution of the FE's contact problem in the FE's units (h, mu_s, k = 1), through
    :func:`cartilage.physical.solve`: the joint is the layer (h = 1 mm, mu_s = 0.5 MPa, k = 1e-15 m^4/(N s)) on a
    flat bone 1 against a rigid (``Layer.rigid()``) bone 2 of radius R, the force F; lengths come back over h,
    pressures over mu_s, times over T_c = 1/chi (chi = 3 mu_s k / h^2 here)."""
    from ... import physical
    from ...loads import StepLoad

    h, mu, k = 1e-3, 5e5, 1e-15
    a0 = 1.0 / h_over_a
    R = a0**2 / (4 * strain)
    F = math.pi * a0**6 / (32 * R)
    layer = physical.Layer(thickness=h, shear_modulus=mu, permeability=k)
    with warnings.catch_warnings():  # R / h in the thousands: the thin-layer limit on purpose, not a unit mistake
        warnings.simplefilter("ignore", physical.UnitWarning)
        joint = physical.Joint(layers=(layer, physical.Layer.rigid()), radii=((math.inf, math.inf), (R * h, R * h)))
    t = np.asarray(times_over_Tc, float) / joint.chi
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # h/b = 0.15 is beyond the model's stated limit: that is the point
        sol = physical.solve(joint, StepLoad(F * mu * h**2), t, order=0)
    return {"t_over_Tc": np.asarray(times_over_Tc, float), "delta": sol.approach / h, "a": sol.semi_axes[:, 0] / h,
            "p0": sol.peak_pressure / mu, "chi": joint.chi * h**2 / (mu * k), "chi_printed": joint.chi_printed *
            h**2 / (mu * k), "F": F, "R": R}


def creep_time(t, delta, start: float = 0.1 / CHI) -> dict:
    """The FE's creep rate from its approach history: the zero-order law is (delta / delta(0+))^3 = 1 + chi t (a
    step force: a^6 and so delta^3 grow like K F = F (1 + chi t)); ``chi_fit`` the least-squares slope of
    (delta / delta(0+))^3 - 1 against t, ``chi_log``: delta = D (1 + chi t)^(1/3) fitted with D free (log least
    squares), ``t_double``: the time at which (delta / delta(0+))^3 = 2 (1/chi in zero order), and
    ``chi_window``: the slope of (delta / delta(0+))^3 = 1 + chi t fitted over ``start`` <= t (past the early
    transient; by default 0.1 T_c in the one-layer runs' units)."""
    from scipy.optimize import least_squares

    t, delta = np.asarray(t, float), np.asarray(delta, float)
    y = (delta / delta[0]) ** 3 - 1.0
    chi_fit = float(np.sum(y * t) / np.sum(t * t))
    fit = least_squares(lambda q: np.log(q[0]) + np.log1p(q[1] * t) / 3.0 - np.log(delta), [delta[0], CHI],
                        bounds=([1e-12, 1e-6], [np.inf, np.inf]))
    j = int(np.argmax(y >= 1.0))
    t_double = float(t[j - 1] + (1.0 - y[j - 1]) * (t[j] - t[j - 1]) / (y[j] - y[j - 1])) if y[-1] >= 1 else math.nan
    w = t >= start - 1e-12
    chi_window = float(np.sum(y[w] * t[w]) / np.sum(t[w] * t[w]))
    return {"chi_fit": chi_fit, "chi_log": float(fit.x[1]), "D_log": float(fit.x[0]), "t_double": t_double,
            "chi_window": chi_window}


def ladder(checks, contact) -> list:
    """The lateral ladder of the one-layer contact runs at h/a = 0.15, free-draining (:data:`CHECKS` beside the stored
    run): for each, its label, the lateral element over h (1.3 a_max / nr), the approach at 3 T_c over its value at
    0+ and the time to (delta/delta(0+))^3 = 2 over T_c; the coarsest first."""
    a_max = (1.0 / 0.15) * (1.0 + 3.0) ** (1.0 / 6.0)
    stored = [r for r in contact if r["h_over_a"] == 0.15 and r["top"] == "free-draining"]
    main = next(r for r in checks["creep_rates"] if r["h_over_a"] == 0.15)
    entries = [{"label": f"stored (nr {int(stored[0]['nr'])})", "nr": int(stored[0]["nr"]), "rows": stored,
                "t_double": main["t_double"]}]
    for v in checks["contact_checks"]:
        entries.append({"label": v["label"], "nr": int(v["rows"][0]["nr"]), "rows": v["rows"],
                        "t_double": v["t_double"]})
    out = [{"label": e["label"], "element": 1.3 * a_max / e["nr"], "t_double": e["t_double"] * CHI,
            "ratio": e["rows"][-1]["delta_fe"] / e["rows"][0]["delta_fe"]} for e in entries]
    return sorted(out, key=lambda e: -e["element"])


def contact_rows(h_over_a: float, settings=None, progress=None):
    """The FE contact run at one h/a beside the thin layer at CONTACT_TIMES; and the measured creep time."""
    from .solver import contact

    s = dict(CONTACT)
    s.update(settings or {})
    tc = np.asarray(CONTACT_TIMES)
    start = time.perf_counter()
    run = contact(h_over_a, tc / CHI, progress=progress, **s)
    seconds = time.perf_counter() - start
    thin = thin_layer(h_over_a, tc, s["strain"])
    rows = []
    for i, t in enumerate(tc):
        rows.append({"h_over_a": h_over_a, "t_over_Tc": t, "delta_fe": run["delta"][i], "delta_thin": thin["delta"][i],
                     "a_fe": run["a"][i], "a_thin": thin["a"][i], "p0_fe": run["p0"][i], "p0_thin": thin["p0"][i],
                     "force_check": run["force"][i], "nz": s["nz"], "nr": s["nr"], "steps": s["steps"],
                     "penalty": s["penalty"], "scheme": s["scheme"],
                     "top": "free-draining" if s.get("drain_top", True) else "sealed"})
    hist = run["history"]
    keep = hist["t"] <= 3.0 / CHI + 1e-12
    fit = creep_time(hist["t"][keep], hist["delta"][keep])
    a_fit = float(np.polyfit(hist["t"][keep], (hist["a"][keep] / hist["a"][0]) ** 6 - 1.0, 1)[0])
    info = {"h_over_a": h_over_a, **fit, "chi_a6": a_fit, "chi_library": thin["chi"],
            "chi_printed_two_identical_layers": 2 * thin["chi"], "F": run["F"], "R": run["R"],
            "dofs": run["dofs"], "unsettled_steps": run["unsettled"], "time_s": round(seconds, 1),
            "max_switch_passes": int(np.max(hist["switch_passes"])),
            "history": {k: v.tolist() for k, v in hist.items()}, "settings": s}
    return rows, info


def compute(progress=print):
    """The validation (CSV), the contact runs (CSV) and the checks (JSON): convergence, the contact runs' creep
    rates, and the contact checks at h/a = 0.15 (:data:`CHECKS`: lateral refinement, first step, penalty)."""
    from importlib.metadata import version

    from . import solver

    progress = progress or (lambda text: None)
    start = time.perf_counter()
    rows = validation()
    progress("validation done")
    checks = {"provenance": store.provenance("biphasic", {"stored": STORED, "contact": CONTACT}),
              "library": f"NGSolve {version('ngsolve')}", "convergence": convergence(progress)}
    contact, rates = [], []
    for hoa in H_OVER_A:
        r, info = contact_rows(hoa)
        contact.extend(r)
        rates.append(info)
        progress(f"contact h/a = {hoa}: chi_fit {info['chi_fit']:.4g} ({info['time_s']} s)")
    checks["creep_rates"] = rates
    sealed = []
    for hoa in H_OVER_A:
        r, info = contact_rows(hoa, SEALED)
        contact.extend(r)
        info.pop("history")
        sealed.append(info)
        progress(f"contact h/a = {hoa}, top sealed: chi_fit {info['chi_fit']:.4g} ({info['time_s']} s)")
    checks["creep_rates_sealed"] = sealed
    variants = []
    for label, settings in CHECKS:
        r, info = contact_rows(0.15, settings)
        info.pop("history")
        variants.append({"label": label, "rows": r, **info})
        progress(f"check {label}: chi_fit {info['chi_fit']:.4g}")
    checks["contact_checks"] = variants
    checks["smoothing"] = solver.SMOOTHING
    checks["time_s"] = round(time.perf_counter() - start, 1)
    return rows, contact, checks


def save(data, folder=None) -> None:
    rows, contact, checks = data
    store.write_csv(store.path(FILES[0], folder), rows)
    store.write_csv(store.path(FILES[1], folder), contact)
    store.write_json(store.path(FILES[2], folder), checks, default=float)


def load(folder=None):
    """(validation rows, contact rows, checks)."""
    checks = store.read_json("biphasic", FILES[2], folder)
    return store.read_csv("biphasic", FILES[0], folder), store.read_csv("biphasic", FILES[1], folder), checks


DATASET = store.register(store.Dataset(
    "biphasic", FILES, compute, save, load,
    "the thin-layer model's time dependence against a linear biphasic finite-element peer (confined compression "
    "validation, contact creep)", "about 25 minutes",
    requires="requirements-fe.txt (NGSolve; make fe-data installs it)", available=available))

from . import creep  # noqa: E402  (registers the data set biphasic-cases)
