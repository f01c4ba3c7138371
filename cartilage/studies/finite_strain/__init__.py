"""What the tangential displacements really do: the thin-layer model's kinematics against a finite-element peer.

At the instant of loading a biphasic layer with incompressible constituents is an incompressible elastic solid. The
peer (:mod:`~cartilage.studies.finite_strain.solver`, NGSolve, an optional dependency pinned in
``requirements-fe.txt``) solves one such layer on a rigid bone in frictionless contact with a rigid body, in five
formulations that switch on, one at a time, what the thin-layer model of ``EqFP_new`` leaves out or approximates:

* ``linear-normal`` (L0): linear elasticity, and the gap closed by the displacement normal to the bone: the
  kinematics of the paper's model without its tangential term (``EqForW`` in the gap, ``EqForU`` nowhere);
* ``linear`` (L): the gap closed by the vertical displacement of each material point (small-displacement contact);
* ``linear-exact-gap`` (LG): the exact gap between the deformed surfaces, linear elasticity: all the contact
  kinematics that the tangential displacement brings, and nothing else;
* ``neo-hookean`` (N) and ``mooney-rivlin`` (N'): finite strain in the bulk too, with the same small-strain G.

Two cases (:data:`CASES`): **S**, a layer on a convex bone against a rigid plane, and **P**, a layer on a flat
base against a rigid paraboloid (the thin-layer chapter's configuration); each at thickness over thin-layer
contact radius ``h/a`` in :data:`H_OVER_A` and mean strain ``approach / h`` in :data:`STRAINS` (the thickness is
then ``h = 4 R strain (h/a)^2``: a = sqrt(4 R delta)). Lengths are over the radius R of the curved body, forces
over G R^2, pressures over G.

What the first order in the strain predicts, by variant (:func:`predicted_change`): the thin-layer problem
``-c Lap p = delta - A r^2 + kappa t r p'`` with ``c = h^3 / 3G`` (``m_inf``), the surface's outward tangential
displacement ``-t p'`` with ``t = h^2 / 2G`` (``EqForU``) and a kinematic coefficient kappa, solved to first order
in kappa by :func:`cartilage.symbolic.formulation.tangential_first_order` (sympy): at equal force the contact
radius does not change, the approach grows by ``kappa delta / (4 A h)`` and the peak pressure by a third of that.
"""

from __future__ import annotations

import functools
import math
import time

import numpy as np

from ... import store
from ...errors import ConvergenceError
from .. import missing, thin_layer

__all__ = ["CASES", "H_OVER_A", "STRAINS", "SWEEP", "MODELS", "LEVEL", "PENALTY", "VARIANTS", "available",
           "thickness", "run_case", "equal_force", "predicted_change", "changes", "compute", "save", "load",
           "DATASET", "FILES"]

#: the cases: the radius of the layer's surface and of the rigid body (math.inf: flat), R = 1
CASES = {"S": {"layer": 1.0, "rigid": math.inf, "title": "a layer on a convex bone against a rigid plane"},
         "P": {"layer": math.inf, "rigid": 1.0, "title": "a layer on a flat base against a rigid paraboloid"}}
H_OVER_A = (0.05, 0.1, 0.2)
STRAINS = (0.01, 0.03, 0.1, 0.3)
#: the approaches solved, over the case's approach strain * h: the equal-force values are interpolated among them
#: (a finite-strain run may stop short of the last ones at 30 % strain: ``sweep_reached`` in the data)
SWEEP = (0.7, 0.85, 1.0, 1.1, 1.25, 1.4)
MODELS = ("linear-normal", "linear", "linear-exact-gap", "neo-hookean", "mooney-rivlin")
BASELINE = "linear-normal"
#: the mesh level and the penalty of the stored data (solver.Setup; the checks refine both)
LEVEL = 1
PENALTY = 100.0
#: the kinematic coefficient kappa R of each reading of the paper's form, by case (module docstring), and the
#: complete first order of the contact geometry, "with traction" (kappa = None: the kinematic term and the inclined
#: traction's r p' part cancel; what remains is the zero-order term mu p, mu = 2 t / R)
VARIANTS = {
    "none": {"S": 0.0, "P": 0.0},
    "consistent": {"S": 1.0, "P": 1.0},  # every first-order term of the exact gap, -u . grad w included
    "as printed": {"S": 1.0, "P": 0.0},  # u . grad Phi_n of the layer's own bone
    "horizontal": {"S": -1.0, "P": 0.0},  # horizontal displacements: Phi(x - u), the sign opposite to the print
    "with traction": {"S": None, "P": None},  # the consistent kinematics and the inclined contact traction
}
FILES = ("finite-strain.csv", "finite-strain-checks.json")


def available() -> str:
    """"" when NGSolve can be imported, otherwise what to install."""
    reason = missing("ngsolve")
    return reason and f"{reason} (make fe-data does it)"


def thickness(h_over_a: float, strain: float, R: float = 1.0) -> float:
    """The layer's thickness at which the target approach ``strain * h`` has thin-layer radius ``h / h_over_a``."""
    if not (0 < h_over_a and 0 < strain < 1):
        raise ValueError(f"h_over_a must be positive and strain in (0, 1), got {h_over_a}, {strain}")
    return 4.0 * R * strain * h_over_a**2


def _setup(case, h, approaches, level, penalty):
    from .solver import Body, Setup

    spec = CASES[case]
    return Setup(lower=Body(spec["layer"], h), upper=Body(spec["rigid"]), approaches=tuple(approaches), level=level,
                 penalty=penalty)


def run_case(case: str, h_over_a: float, strain: float, model: str, level: int = LEVEL, penalty: float = PENALTY,
             sweep=SWEEP) -> dict:
    """One (case, h/a, strain, model): the force, contact radius and peak pressure at each approach of the sweep."""
    from .solver import solve

    if case not in CASES:
        raise ValueError(f"case = {case!r} is not one of {', '.join(CASES)}")
    h = thickness(h_over_a, strain)
    target = strain * h
    start = time.perf_counter()
    out = solve(_setup(case, h, [target * f for f in sweep], level, penalty), model, partial=True)
    if target not in out["approach"]:
        raise ConvergenceError(f"case {case}, h/a = {h_over_a}, strain {strain}, {model}: the peer did not reach the "
                               f"approach {target:.4g} (it stopped at {out['failed_at']:.4g})", [])
    return {"case": case, "model": model, "h_over_a": h_over_a, "strain": strain, "thickness": h,
            "target": target, "approach": out["approach"], "force": out["force"],
            "contact_radius": out["contact_radius"], "peak_pressure": out["peak_pressure"],
            "incompressibility": max(out["incompressibility"]), "newton": int(sum(out["newton"])),
            "dofs": out["mesh"]["dofs"], "level": level, "penalty": penalty,
            "time_s": round(time.perf_counter() - start, 2), "surface": out["surface"],
            "reached": out["approach"][-1] / target}


def equal_force(run: dict, force: float) -> dict:
    """The approach, contact radius and peak pressure of a run at a given force: cubic interpolation in
    log(force) among the sweep's points; ValueError outside them."""
    F = np.log(np.asarray(run["force"]))
    if not (F[0] <= math.log(force) <= F[-1]) or np.any(np.diff(F) <= 0):
        raise ValueError(f"force {force:.4g} is outside the run's range {math.exp(F[0]):.4g} to "
                         f"{math.exp(F[-1]):.4g} (case {run['case']}, {run['model']}): widen SWEEP")
    from scipy.interpolate import CubicSpline

    out = {}
    for key in ("approach", "contact_radius", "peak_pressure"):
        out[key] = float(np.exp(CubicSpline(F, np.log(np.asarray(run[key])))(math.log(force))))
    return out


def predicted_change(case: str, variant: str, h_over_a: float, strain: float) -> dict:
    """The first-order relative change at equal force of approach, contact radius and peak pressure that a reading
    predicts (module docstring): for a kinematic term ``kappa t r p'`` the coefficients of
    ``symbolic.formulation.tangential_first_order`` times ``kappa delta / (A h)``; "with traction" those of
    ``traction_first_order`` times ``mu a0^2 / c = 8 t delta / c = 12 delta / h`` (mu = 2 t / R, t = h^2/2G,
    c = h^3/3G, a0^2 = 2 delta / A)."""
    if variant not in VARIANTS:
        raise ValueError(f"variant = {variant!r} is not one of {', '.join(VARIANTS)}")
    A = _A(case)
    h = thickness(h_over_a, strain)
    delta = strain * h
    kappa = VARIANTS[variant][case]
    if kappa is None:
        coefficients, scale = _coefficients("traction"), 8.0 * delta * (h**2 / 2.0) / (h**3 / 3.0)
    else:
        coefficients, scale = _coefficients("tangential"), kappa * delta / (A * h)
    return {q: coefficients[q] * scale for q in ("approach", "contact_radius", "peak_pressure")}


@functools.cache
def _coefficients(kind: str) -> dict:
    """The sympy coefficients of ``tangential_first_order`` or ``traction_first_order`` as floats, derived once per
    process (each derivation takes about a second)."""
    from ...symbolic.formulation import tangential_first_order, traction_first_order

    derived = tangential_first_order() if kind == "tangential" else traction_first_order()
    return {q: float(derived[q]) for q in ("approach", "contact_radius", "peak_pressure")}


#: the numerical columns of a stored row (NaN where the run failed: ``status`` says why)
NUMBERS = ("thickness", "approach", "force", "contact_radius", "peak_pressure", "force_ratio_thin",
           "approach_equal_force", "contact_radius_equal_force", "peak_pressure_equal_force", "incompressibility",
           "newton", "dofs", "level", "penalty", "sweep_reached", "time_s")


def _failed(case, model, h_over_a, strain, level, penalty, reason):
    row = {"case": case, "model": model, "h_over_a": h_over_a, "strain": strain, "status": reason}
    row.update({k: math.nan for k in NUMBERS})
    row.update({"thickness": thickness(h_over_a, strain), "level": level, "penalty": penalty})
    return row


def _row(run, baseline_force):
    i = run["approach"].index(run["target"])
    A = _A(run["case"])
    thin = thin_layer.thin_layer_solution(A, A, 1.0, run["thickness"], run["approach"][i])
    try:
        eq = equal_force(run, baseline_force)
        status = "ok"
    except ValueError as error:
        eq = {k: math.nan for k in ("approach", "contact_radius", "peak_pressure")}
        status = str(error)
    return {"case": run["case"], "model": run["model"], "h_over_a": run["h_over_a"], "strain": run["strain"],
            "status": status,
            "thickness": run["thickness"], "approach": run["approach"][i], "force": run["force"][i],
            "contact_radius": run["contact_radius"][i], "peak_pressure": run["peak_pressure"][i],
            "force_ratio_thin": run["force"][i] / thin["force"],
            "approach_equal_force": eq["approach"], "contact_radius_equal_force": eq["contact_radius"],
            "peak_pressure_equal_force": eq["peak_pressure"], "incompressibility": run["incompressibility"],
            "newton": run["newton"], "dofs": run["dofs"], "level": run["level"], "penalty": run["penalty"],
            "sweep_reached": run["reached"], "time_s": run["time_s"]}


def _A(case):
    spec = CASES[case]
    return 0.5 * sum(0.0 if math.isinf(r) else 1.0 / r for r in (spec["layer"], spec["rigid"]))


def rows_for(case, h_over_a, strain, level=LEVEL, penalty=PENALTY, models=MODELS, progress=None):
    """The stored rows of one (case, h/a, strain): every model at the target approach and at the baseline's
    force there."""
    runs, failures = {}, {}
    for model in models:
        try:
            runs[model] = run_case(case, h_over_a, strain, model, level, penalty)
        except ConvergenceError as error:
            if model == BASELINE:
                raise
            failures[model] = str(error).split(";")[0]
            if progress:
                progress(f"  {model}: failed ({failures[model]})")
            continue
        if progress:
            progress(f"  {model}: force {runs[model]['force'][SWEEP.index(1.0)]:.5g} ({runs[model]['time_s']:.1f} s)")
    base = runs[BASELINE]
    F = base["force"][base["approach"].index(base["target"])]
    rows = []
    for model in models:
        rows.append(_row(runs[model], F) if model in runs
                    else _failed(case, model, h_over_a, strain, level, penalty, failures[model]))
    return rows, runs


def surface_view(surface: dict, case: str, strain: float, h_over_a: float = 0.1) -> dict:
    """A stored surface (solver's ``surface``, at the sweep's last approach) over the thin-layer radius and the
    approach: the FE's displacement along the surface and horizontally, and ``EqForU`` applied to the FE's own
    pressure, ``-(h^2 / 2G) dp/ds`` (G = 1), in the zone where the pressure is positive."""
    h = thickness(h_over_a, strain)
    approach = surface["approach"]
    a = math.sqrt(2.0 * approach / _A(case))
    s_ = np.asarray(surface["s"])
    p = np.asarray(surface["pressure"])
    zone = p > 0
    predicted = -(h**2 / 2.0) * np.gradient(p, s_)
    return {"s_over_a": s_[zone] / a, "along": np.asarray(surface["along"])[zone] / approach,
            "horizontal": np.asarray(surface["u_r"])[zone] / approach, "predicted": predicted[zone] / approach}


def kinematics_check(result, strain: float = 0.01, model: str = "linear", inner: float = 0.8) -> dict:
    """``EqForU`` on the FE's pressure against the FE's surface displacement (:func:`surface_view`), by case: the
    root-mean-square difference over the inner part of the zone (s < inner a, where dp/ds is not the edge's
    difference quotient), relative to the root mean square of the FE's displacement, along the surface and
    horizontally."""
    out = {}
    for case in CASES:
        surface = next(s for s in result["surfaces"] if s["case"] == case and s["strain"] == strain
                       and s["model"] == model)
        view = surface_view(surface, case, strain)
        keep = view["s_over_a"] < inner
        out[case] = {}
        for component in ("along", "horizontal"):
            fe, predicted = view[component][keep], view["predicted"][keep]
            out[case][component] = float(np.sqrt(np.mean((predicted - fe) ** 2)) / np.sqrt(np.mean(fe**2)))
    return out


def changes(rows, model: str, baseline: str = BASELINE) -> list:
    """For each (case, h/a, strain): the relative change at equal force of approach, contact radius and peak from
    the baseline to ``model``, beside what each variant predicts."""
    index = {(r["case"], r["h_over_a"], r["strain"], r["model"]): r for r in rows}
    out = []
    for (case, hoa, strain, m), row in index.items():
        if m != model or (case, hoa, strain, baseline) not in index:
            continue
        base = index[(case, hoa, strain, baseline)]
        if row.get("status", "ok") != "ok":
            continue
        entry = {"case": case, "h_over_a": hoa, "strain": strain}
        for q in ("approach", "contact_radius", "peak_pressure"):
            entry[q] = row[f"{q}_equal_force"] / base[q] - 1.0
        for variant in VARIANTS:
            entry[variant] = predicted_change(case, variant, hoa, strain)["approach"]
        out.append(entry)
    return out


def verdict(rows, h_over_a: float | None = None) -> list:
    """The table of the verdict: for each (case, h/a, strain), the relative changes at equal force from L0 of the
    approach, contact radius and peak pressure to the exact gap alone (LG), to neo-Hookean (N) and to
    Mooney-Rivlin (N'), the N-N' spread of the approach, and each variant's predicted change of the approach."""
    short = {"linear": "L", "linear-exact-gap": "LG", "neo-hookean": "N", "mooney-rivlin": "MR"}
    blank = {f"{tag}_{q}": math.nan for tag in short.values() for q in ("approach", "contact_radius", "peak_pressure")}
    by = {(e["case"], e["h_over_a"], e["strain"]): {"case": e["case"], "h_over_a": e["h_over_a"],
                                                    "strain": e["strain"], **{v: e[v] for v in VARIANTS}, **blank}
          for e in changes(rows, "linear")}
    for model, tag in short.items():
        for e in changes(rows, model):
            entry = by[(e["case"], e["h_over_a"], e["strain"])]
            for q in ("approach", "contact_radius", "peak_pressure"):
                entry[f"{tag}_{q}"] = e[q]
    out = []
    for entry in by.values():
        entry["spread"] = abs(entry["N_approach"] - entry["MR_approach"])
        if h_over_a is None or entry["h_over_a"] == h_over_a:
            out.append(entry)
    return sorted(out, key=lambda e: (list(CASES).index(e["case"]), e["h_over_a"], e["strain"]))


def summary(rows=None, result=None) -> dict:
    """The numbers the tangential chapter cites, from the stored runs."""
    if rows is None:
        rows, result = load()
    index = {(r["case"], r["h_over_a"], r["strain"], r["model"]): r for r in rows}
    table = verdict(rows)
    peer = {r["h_over_b"]: r["force_ratio"] for r in thin_layer.load()[0] if r["e1"] == 1.0}
    cm = [index[("P", hoa, STRAINS[0], BASELINE)]["force_ratio_thin"] / peer[hoa] - 1 for hoa in H_OVER_A]
    thin = {case: [abs(index[(case, hoa, STRAINS[0], BASELINE)]["force_ratio_thin"] - 1) for hoa in H_OVER_A]
            for case in CASES}
    order = {case: math.log(thin[case][1] / thin[case][0]) / math.log(H_OVER_A[1] / H_OVER_A[0]) for case in CASES}
    base = [r for r in rows if r["h_over_a"] == 0.1 and r["strain"] == 0.1]
    moved = []
    groups = {}
    for r in result["refinement"]:
        groups.setdefault((r["case"], r["level"], r["penalty"]), []).append(r)
    for (case, _, _), group in groups.items():
        ref = {r["model"]: r for r in base if r["case"] == case}
        var = {r["model"]: r for r in group}
        for model in MODELS:
            change_ref = ref[model]["approach_equal_force"] / ref[BASELINE]["approach"]
            change_var = var[model]["approach_equal_force"] / var[BASELINE]["approach"]
            moved.append(abs(change_var - change_ref))
    lowest = [e for e in table if e["strain"] == STRAINS[0]]

    def largest(values):
        values = [v for v in values if math.isfinite(v)]
        return max(values)

    return {
        "cm_max": max(abs(c) for c in cm), "thin_order": order, "thin_errors": thin,
        "refinement_moved": max(moved), "incompressibility": max(r["incompressibility"] for r in rows),
        "lg_over_consistent": [e["LG_approach"] / e["consistent"] for e in lowest],
        "lg_over_traction": [e["LG_approach"] / e["with traction"] for e in lowest],
        "lg_over_traction_thinnest": [e["LG_approach"] / e["with traction"] for e in lowest
                                      if e["h_over_a"] == min(H_OVER_A)],
        "n_over_strain": largest(abs(e["N_approach"]) / e["strain"] for e in table),
        "mr_over_strain": largest(abs(e["MR_approach"]) / e["strain"] for e in table),
        "lg_over_strain": [e["LG_approach"] / e["strain"] for e in table if math.isfinite(e["LG_approach"])],
        "spread_over_strain": largest(e["spread"] / e["strain"] for e in table),
        "n_radius_over_strain": largest(abs(e["N_contact_radius"]) / e["strain"] for e in table),
        "n_peak_over_strain": largest(abs(e["N_peak_pressure"]) / e["strain"] for e in table),
        "failures": failures(rows), "table": table,
    }


def checks(progress=None) -> dict:
    """Refinement of the mesh (S and P) and of the penalty (P) at h/a = 0.1, strain 0.1, every model: the changes
    at equal force must not move with either."""
    out = {"refinement": []}
    for case, variations in (("P", ((LEVEL + 1, PENALTY), (LEVEL, 4 * PENALTY))), ("S", ((LEVEL + 1, PENALTY),))):
        for level, penalty in variations:
            if progress:
                progress(f"check: case {case}, level {level}, penalty {penalty:g}")
            rows, _ = rows_for(case, 0.1, 0.1, level, penalty)
            out["refinement"].extend(rows)
    return out


def compute(progress=print):
    """Every case, h/a and strain in every model, then the checks: (rows, checks). About ten minutes on two cores."""
    from importlib.metadata import version

    progress = progress or (lambda text: None)
    rows, surfaces = [], []
    grid = [(c, hoa, s) for c in CASES for hoa in H_OVER_A for s in STRAINS]
    for i, (case, hoa, strain) in enumerate(grid, start=1):
        progress(f"[{i}/{len(grid)}] case {case}, h/a = {hoa}, strain {strain}")
        new, runs = rows_for(case, hoa, strain, progress=progress)
        rows.extend(new)
        if hoa == 0.1:
            for model, run in runs.items():
                surfaces.append({"case": case, "strain": strain, "model": model, "approach": run["approach"][-1],
                                 **run["surface"]})
    result = {"provenance": store.provenance("finite-strain", {"level": LEVEL, "penalty": PENALTY,
                                                               "sweep": SWEEP, "models": MODELS}),
              "library": f"NGSolve {version('ngsolve')}",
              "mesh": "structured P2-P1 Taylor-Hood triangles on exact circles, 8 through the layer at level 1, "
                      "60 across 1.25 times the widest zone",
              "enforcement": "penalty k/2 <penetration>^2, k = penalty * G a^2 / h^3, Newton with line search",
              "surfaces": surfaces}
    result.update(checks(progress))
    return rows, result


def save(data, folder=None) -> None:
    rows, result = data
    store.write_csv(store.path(FILES[0], folder), rows)
    store.write_json(store.path(FILES[1], folder), result)


def failures(rows) -> list:
    """The stored runs that did not give a value at the baseline's force, with the reason."""
    return [r for r in rows if r.get("status", "ok") != "ok"]


def load(folder=None):
    """The stored rows (dicts) and the checks' JSON."""
    return (store.read_csv("finite-strain", FILES[0], folder, columns=("case", "model", "strain")),
            store.read_json("finite-strain", FILES[1], folder))


DATASET = store.register(store.Dataset(
    "finite-strain", FILES, compute, save, load,
    "the thin-layer kinematics against a finite-strain finite-element peer (tangential chapter)", "about an hour",
    requires="requirements-fe.txt (NGSolve; make fe-data installs it)", available=available))

__all__ += ["rows_for", "checks", "BASELINE", "surface_view", "verdict", "summary", "kinematics_check", "failures",
            "NUMBERS"]
