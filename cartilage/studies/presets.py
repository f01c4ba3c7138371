"""Eight joints from the literature as physical inputs: the knee (healthy and osteoarthritic), the hip and the
ankle, each standing (a held load) and walking (a ramp to the peak of stance). The joints chapter tabulates
them; their runs are stored in ``book/data/presets.json`` (data set "presets", ``python -m cartilage data presets``,
minutes): order 0, the model without a tangential term (:data:`SUPPORTED`, what the tangential chapter's peer
supports), and order 1 and the reference in each reading of the paper's tangential term (:data:`READINGS`), side by
side.

Every number comes from a source in ``book/references.bib`` (the comments name it); ``tests/test_physical.py``
reads them back. Each preset's contact zone is checked against the limits of the model
(:data:`cartilage.physical.LIMITS`), and the stored runs record which limits it exceeds.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .. import first_order, store
from ..loads import PiecewiseLinearLoad, RampLoad, StepLoad
from ..physical import DEFAULT_KINEMATICS, KINEMATICS, TANGENTIAL_SIGN, Joint, Layer, ValidityWarning, solve
from ..physical import reference_force as physical_reference_force

__all__ = ["PRESETS", "SURFACES", "ASSUMPTIONS", "SETTINGS", "QUANTITIES", "times", "groups", "run", "compute", "save",
           "load", "DATASET", "READINGS", "SUPPORTED", "anatomy", "window", "thickness_ratios", "tangential_changes",
           "summary"]


def _knee(healthy: bool) -> Joint:
    # Athanasiou1991 (femur, creep indentation, human medial condyle), Keenan2009 (tibial plateau ranges),
    # Seidenstuecker2019 (tibial thickness 2.25 mm healthy, 2.00 mm medial OA; instantaneous modulus -39 %),
    # ShepherdSeedhom1999 (femoral thickness), KneeSurfacesFARO (radii: condyle 20 mm frontal, its sagittal 30 x 23
    # mm ellipse giving 39 mm = 30^2/23 at the distal point; plateau flat sagittally, -22 mm frontally)
    # OA (Seidenstuecker2019): tibial cartilage 2.00 mm against 2.25 mm (applied to both layers), modulus -39 %
    # (instantaneous; applied to the aggregate modulus); permeability x3 (an assumption inside the x2..x5 reported)
    h, H, k = (1.0, 1.0, 1.0) if healthy else (2.00 / 2.25, 0.61, 3.0)
    femur = Layer(thickness=h * 2.15e-3, aggregate_modulus=H * 0.59e6, poisson_ratio=0.13, permeability=k * 1.2e-15,
                  name="femoral condyle")
    tibia = Layer(thickness=h * 2.25e-3, aggregate_modulus=H * 0.80e6, poisson_ratio=0.02, permeability=k * 3.0e-15,
                  name="tibial plateau")
    return Joint((femur, tibia), ((0.039, 0.020), (math.inf, -0.022)),
                 name="knee, medial compartment" + ("" if healthy else ", osteoarthritic"))


def _hip() -> Joint:
    # Wyler2007 (thickness ranges), Jamali2013 (head radius), Bullough1968 (incongruity); moduli typical values
    layer = dict(aggregate_modulus=1.2e6, poisson_ratio=0.05, permeability=1.0e-15)
    return Joint((Layer(thickness=1.4e-3, name="femoral head", **layer), Layer(thickness=1.6e-3, name="acetabulum",
                                                                                **layer)),
                 ((0.024, 0.024), (-0.0245, -0.0245)), name="hip")


def _ankle() -> Joint:
    # Athanasiou1995 (ankle cartilage properties), TalarDome2019 (talar sagittal radius 19.4 mm); the tibial
    # radius and the nearly flat frontal profile (B > 0 is needed by the model) are assumptions
    layer = dict(aggregate_modulus=1.1e6, poisson_ratio=0.05, permeability=1.2e-15)
    talus, tibia = Layer(thickness=1.3e-3, name="talus", **layer), Layer(thickness=1.2e-3, name="distal tibia", **layer)
    return Joint((talus, tibia), ((0.0194, 0.5), (-0.021, math.inf)), name="ankle")


def _walking(peak: float, rise: float) -> RampLoad:
    return RampLoad(peak / rise, t_hold=rise)


#: name -> (Joint, load history in N and s, description, bibtex keys). Body weight 750 N where sources give BW.
PRESETS = {
    "knee, standing": (_knee(True), StepLoad(560.0),
                       "healthy medial knee, two-legged stance: 0.7 of 1.07 BW on the medial compartment, held",
                       ["Athanasiou1991", "Keenan2009", "ShepherdSeedhom1999", "Seidenstuecker2019", "Kutzner2010",
                        "KneeSurfacesFARO", "MurlimanjuTibialPlateau", "Fukubayashi1980"]),
    "knee, walking": (_knee(True), _walking(1370.0, 0.15),
                      "healthy medial knee, walking: 0.7 of 2.61 BW reached in 0.15 s",
                      ["Athanasiou1991", "Keenan2009", "Kutzner2010", "KneeSurfacesFARO", "MurlimanjuTibialPlateau"]),
    "OA knee, standing": (_knee(False), StepLoad(560.0),
                          "osteoarthritic medial knee, stance: thickness x0.89, aggregate modulus x0.61, "
                          "permeability x3 of the healthy knee",
                          ["Seidenstuecker2019", "Ebrahimi2019", "Setton1999", "ArmstrongMow1982"]),
    "OA knee, walking": (_knee(False), _walking(1370.0, 0.15), "osteoarthritic medial knee, walking",
                         ["Seidenstuecker2019", "Ebrahimi2019", "Kutzner2010"]),
    "hip, standing": (_hip(), StepLoad(675.0), "hip, two-legged stance: 0.9 BW, held",
                      ["Wyler2007", "Jamali2013", "Cho2015", "Bullough1968", "Bergmann2001"]),
    "hip, walking": (_hip(), _walking(1785.0, 0.15), "hip, walking: 2.38 BW reached in 0.15 s",
                     ["Bergmann2001", "Jamali2013"]),
    "ankle, standing": (_ankle(), StepLoad(375.0), "ankle, two-legged stance: 0.5 BW, held",
                        ["Athanasiou1995", "TalarDome2019", "Hayes2006"]),
    "ankle, walking": (_ankle(), _walking(2925.0, 0.4), "ankle, walking: 3.9 BW reached in 0.4 s (a model estimate)",
                       ["Athanasiou1995", "ProcterPaul1982", "TalarDome2019"]),
}


# --------------------------------------------------------------------------- the presets against their anatomy

#: the articular surface a joint's contact zone must stay inside: half its extent along the joint's first
#: (sagittal) and second (frontal) direction in metres (None: no traceable measure), and the source. Bony outlines,
#: a little smaller than the cartilage they carry.
SURFACES = {
    "knee": ((0.0199, 0.01335), "the medial tibial plateau (39.8 × 26.7 mm on dry bone, Murlimanju et al.)"),
    "OA knee": ((0.0199, 0.01335), "the medial tibial plateau (39.8 × 26.7 mm on dry bone, Murlimanju et al.)"),
    "hip": ((None, None), "the femoral head (radius 22-24 mm, Cho et al. 2015, Jamali et al. 2013)"),
    "ankle": ((None, 0.01395), "the talar dome (27.9 mm wide at its middle, Hayes et al. 2006)"),
}
#: what a preset takes without a source, said wherever it is shown
ASSUMPTIONS = {
    "knee": "the condyle's sagittal radius 39 mm is a²/b of the 30 × 23 mm ellipse of the FARO-arm study (derived); "
            "the menisci, which take 70 % of the contact area in a real knee (Fukubayashi and Kurosawa 1980), are "
            "not modelled",
    "OA knee": "the osteoarthritic changes are applied to both layers; the permeability factor 3 is chosen inside the "
               "reported 2 to 5",
    "hip": "the acetabular radius 24.5 mm (a radial clearance of 0.5 mm, less than the 3 mm of cartilage) is an "
           "assumption: no traceable clearance was found (Bullough et al. 1968 describe the incongruity without a "
           "number in the copy at hand); moduli are typical values",
    "ankle": "the tibial radius -21 mm and the nearly flat frontal profile (radius 0.5 m, needed for B > 0) are "
             "assumptions",
}


def _joint_name(name: str) -> str:
    return name.split(",")[0]


def anatomy(name: str, run: dict | None = None) -> list:
    """Why a preset lies outside the model, in words: its contact zone at the last reported time (zero order, from
    the stored run or ``run``) against the articular surface (:data:`SURFACES`) and the limits of the model
    (:data:`cartilage.physical.LIMITS`). An empty list: inside everything that is checked."""
    run = load()["presets"][name] if run is None else run
    zero = run["orders"]["0"]
    a1, a2 = zero["semi_axes"][-1]
    swapped = run["groups"]["swapped"]
    along = (a2, a1) if swapped else (a1, a2)  # the zone's half-extents along the joint's first and second direction
    (h1, h2), source = SURFACES[_joint_name(name)]
    out = []
    for half, zone, direction in ((h1, along[0], "first (sagittal)"), (h2, along[1], "second (frontal)")):
        if half is not None and zone > half:
            out.append(f"the zone is {2e3 * zone:.0f} mm across along the joint's {direction} direction, wider than "
                       f"{source}")
    out += [f["message"].split(":")[0] for f in zero["validity"]]
    return out


def window(name: str, t: float = 0.0) -> tuple:
    """The bounds (F_low, F_high) in newtons on a step load for which the preset's zero-order zone at time t stays
    inside the limits of strain, zone against the radii and thickness against the zone (physical.LIMITS) and
    inside its articular surface. No force does where F_low > F_high.

    At zero order under a step load the semi-axes grow like F^(1/6) and the strain like F^(1/3), so each limit
    bounds the force from one side (thickness from below, the others from above).
    """
    from .. import physical

    joint = PRESETS[name][0]
    F0 = 500.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ValidityWarning)
        res = solve(joint, StepLoad(F0), [t])
    r = {k: float(v[0]) for k, v in physical.ratios(joint, res.t, res.semi_axes, res.strain).items()}
    limit = {L.name: L.limit for L in physical.LIMITS}
    low = F0 * (r["thickness_over_zone"] / limit["thickness_over_zone"]) ** 6
    high = min(F0 * (limit["zone_over_radius"] / r["zone_over_radius"]) ** 6,
               F0 * (limit["strain"] / r["strain"]) ** 3)
    a1, a2 = res.semi_axes[0]
    along = (a2, a1) if joint.swapped else (a1, a2)
    for half, zone in zip(SURFACES[_joint_name(name)][0], along, strict=True):
        if half is not None:
            high = min(high, F0 * (half / zone) ** 6)
    return low, high


# --------------------------------------------------------------------------- the stored runs

#: the settings of the stored runs: time steps and reference grids (fine, and coarse for an error estimate)
SETTINGS = {"steps": 200, "nodes": 48, "coarse_nodes": 32, "standing_times": [0.0, 600.0]}
QUANTITIES = ("semi_axes", "approach", "peak_pressure", "area", "strain")
#: the readings of the paper's tangential term (physical.KINEMATICS) whose first order and reference are stored side
#: by side, for each preset: every reading with a term. What the paper's term would do to a joint depends on the
#: reading, even in its sign; none of them is a prediction for cartilage (:data:`SUPPORTED`).
READINGS = tuple(k for k in KINEMATICS if k != "none")
#: the reading the finite-strain peer supports at the elastic instant (the tangential chapter's verdict): "none", the
#: library's default, under which the first order is the zero order; stored as the presets' zero-order runs
SUPPORTED = DEFAULT_KINEMATICS
FILE = "presets.json"


def times(name: str, settings=SETTINGS) -> list:
    """Reported times (s): loading and 10 minutes later for a held stance; the end of the rise for walking."""
    load = PRESETS[name][1]
    return list(settings["standing_times"]) if isinstance(load, StepLoad) else [float(load.t_hold)]


def groups(joint: Joint, load: PiecewiseLinearLoad, kinematics: str = DEFAULT_KINEMATICS) -> dict:
    """The joint's model parameters and scales, in SI units and dimensionless (for tables), with the tangential
    term's weight ``eps`` (m^2/Pa) and ``eps_hat`` in the reading ``kinematics`` (None where that reading's term is
    not of the paper's form); ``e2`` is the paper's sqrt(B~/A~) (``TildePhi_Eq``), None where B~/A~ <= 0."""
    force = physical_reference_force(load)
    sc = joint.scales(force)
    eps, shape = joint.tangential_term(kinematics)
    return {"e1": joint.e1, "e2": joint.e2, "A": joint.A, "B": joint.B, "m": joint.m, "mu": joint.mu,
            "chi": joint.chi, "chi_printed": joint.chi_printed, "creep_time": 1.0 / joint.chi, "kinematics": kinematics,
            "eps": eps, "eps_hat": joint.eps_hat(force, kinematics) if shape is not None else None,
            "length": sc.length, "pressure": sc.pressure, "swapped": joint.swapped,
            "thickness": [layer.thickness for layer in joint.layers]}


def run(name: str, settings=SETTINGS, orders=("0", "1", "reference", "reference_coarse"), readings=READINGS) -> dict:
    """Order 0 (the model without a tangential term, :data:`SUPPORTED`) and, in each of ``readings``, order 1 and
    the reference (fine and coarse grid) for one preset at its reported times: ``out["orders"]["0"]`` and
    ``out["readings"][reading][order]``, and the tangential term's weights ``out["tangential"][reading]``.

    Each order records its quantities (SI units), the limits of the model it exceeds (``validity``: name, ratio,
    limit, time, message) and any other warning; a failure is recorded as its message.
    """
    joint, load, description, keys = PRESETS[name]
    t = times(name, settings)
    out = {"description": description, "references": keys, "t": t, "groups": groups(joint, load, SUPPORTED),
           "tangential": {}, "orders": {}, "readings": {}}
    runs = {"1": dict(order=1, steps=settings["steps"]),
            "reference": dict(order="reference", steps=settings["steps"], nodes=settings["nodes"]),
            "reference_coarse": dict(order="reference", steps=settings["steps"], nodes=settings["coarse_nodes"])}
    jobs = [(out["orders"], "0", dict(order=0, kinematics=SUPPORTED))] if "0" in orders else []
    for reading in readings:
        g = groups(joint, load, reading)
        out["tangential"][reading] = {"eps": g["eps"], "eps_hat": g["eps_hat"]}
        out["readings"][reading] = {}
        jobs += [(out["readings"][reading], key, kwargs | {"kinematics": reading})
                 for key, kwargs in runs.items() if key in orders]
    for into, key, kwargs in jobs:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                res = solve(joint, load, t, **kwargs)
            except (first_order.ValidityError, first_order.ConvergenceError, ValueError) as error:
                into[key] = {"error": str(error)}
                continue
        into[key] = {q: np.asarray(getattr(res, q)).tolist() for q in QUANTITIES}
        into[key]["validity"] = [{"name": f.name, "value": f.value, "limit": f.limit, "t": f.t,
                                  "message": f.message} for f in res.validity]
        into[key]["warnings"] = sorted({str(w.message) for w in caught if not issubclass(w.category, ValidityWarning)})
        if key == "1":  # how far the first order may be off in the approach (the identity delta01 missed)
            into[key]["error_estimate"] = float(np.max(res.solution.error_estimate))
    return out


def compute(progress=None, settings=SETTINGS) -> dict:
    """Every preset's runs (:func:`run`), in the order of :data:`PRESETS`."""
    data = {}
    for i, name in enumerate(PRESETS, start=1):
        data[name] = run(name, settings)
        if progress:
            progress(f"[{i}/{len(PRESETS)}] {name}")
    return data


def save(data, folder=None) -> None:
    """Write ``presets.json``: the runs, with their settings and provenance."""
    record = store.provenance("presets", SETTINGS) | {
        "tangential_sign": TANGENTIAL_SIGN, "readings": list(READINGS), "supported": SUPPORTED,
        "note": "SI units; semi_axes along the model's x1 (the more curved direction) and x2; see "
                "cartilage/studies/presets.py", "presets": data}
    store.write_json(store.path(FILE, folder), record)


def load(folder=None) -> dict:
    """Read ``presets.json`` (default: the book's)."""
    return store.read_json("presets", FILE, folder, keys=("presets", "settings", "readings", "supported"))


DATASET = store.register(store.Dataset(
    "presets", (FILE,), compute, save, load, "the joint presets at orders 0, 1 and the reference "
    "(joints chapter)", "about 3 minutes"))


# --------------------------------------------------------------------------- what the joints chapter cites

def thickness_ratios(data: dict | None = None) -> dict:
    """h/b of each preset: the thicker layer over the shorter semi-axis at zero order, at the last reported time
    (``data``: :func:`load` ``()["presets"]``; default the book's)."""
    runs = load()["presets"] if data is None else data
    return {name: max(run["groups"]["thickness"]) / run["orders"]["0"]["semi_axes"][-1][0]
            for name, run in runs.items()}


def _reading(reading: str) -> str:
    if reading not in READINGS:
        raise ValueError(f"reading = {reading!r} is not one of the stored readings {', '.join(map(repr, READINGS))} "
                         f"(under {SUPPORTED!r}, the supported one, the paper's term is absent: order 0)")
    return reading


def tangential_changes(data: dict | None = None, *, reading: str) -> dict:
    """What the paper's tangential term, in the stored ``reading`` (:data:`READINGS`), changes in each preset: the
    reference against zero order, in per cent, at the last reported time, for "approach", "area" and
    "peak_pressure" (``data`` as for :func:`thickness_ratios`); None where that reading's run failed."""
    runs = load()["presets"] if data is None else data
    _reading(reading)

    def change(run):
        ref = run["readings"][reading]["reference"]
        if "error" in ref:
            return None
        return {q: 100 * (ref[q][-1] / run["orders"]["0"][q][-1] - 1) for q in ("approach", "area", "peak_pressure")}

    return {name: change(run) for name, run in runs.items()}


def summary(data: dict | None = None, *, reading: str | None = None) -> dict:
    """The numbers the chapters cite about the presets, as numbers (the chapters format them), from the stored runs
    (``data``: :func:`load` ``()["presets"]``; default the book's), with the paper's tangential term in ``reading``
    (one of :data:`READINGS`: the caller names it, so that the text can; without it, only the zero order's numbers).

    Of the zero order, the same in every reading: "strain" is approach / (h1 + h2); "h_over_b" the thicker layer over
    the shorter semi-axis; "creep" the creep time 1/chi in minutes; "creep_gain" the approach's growth over ten minutes
    of standing, in per cent. In the reading: "eps_hat" |eps_hat| of each preset whose term is of the paper's form;
    changes "change_*" are the reference against zero order at the last reported time, in per cent (presets whose
    reference ran); "first_vs_ref" first order against the reference in the approach, in per cent, where the first
    order holds, "zero_vs_ref" zero order against the reference; "first_estimate" the first order's estimated error
    of the approach (its ``error_estimate``, largest over the run), in per cent, and "first_doubtful" how many exceed
    :data:`cartilage.first_order.ACCURACY_WARN`; "first_invalid" how many presets have no first order in it.
    """
    runs = load()["presets"] if data is None else data
    standing = [run for n, run in runs.items() if "standing" in n]
    knee, hip = runs["knee, standing"], runs["hip, standing"]
    zero = {
        "strain": [run["orders"]["0"]["strain"][-1] for run in runs.values()],
        "h_over_b": list(thickness_ratios(runs).values()),
        "creep": [run["groups"]["creep_time"] / 60 for run in runs.values()],
        "creep_gain": [100 * (run["orders"]["0"]["approach"][1] / run["orders"]["0"]["approach"][0] - 1)
                       for run in standing],
        "knee_strain": knee["orders"]["0"]["strain"][-1],
        "knee_b2": knee["orders"]["0"]["semi_axes"][-1][1], "knee_R2": PRESETS["knee, standing"][0].radii[0][1],
        "hip_b": hip["orders"]["0"]["semi_axes"][-1][0], "hip_R": PRESETS["hip, standing"][0].radii[0][0],
        "knee_area": knee["orders"]["0"]["area"][-1],
    }
    if reading is None:
        return zero
    _reading(reading)
    orders = {name: run["readings"][reading] for name, run in runs.items()}

    def change(name, q):
        return 100 * (orders[name]["reference"][q][-1] / runs[name]["orders"]["0"][q][-1] - 1)

    ran = [n for n in runs if "error" not in orders[n]["reference"]]
    valid = [n for n in ran if "error" not in orders[n]["1"]]
    return zero | {
        "reading": reading,
        "eps_hat": [abs(run["tangential"][reading]["eps_hat"]) for run in runs.values()
                    if run["tangential"][reading]["eps_hat"] is not None],
        "change_approach": [change(n, "approach") for n in ran],
        "change_peak": [change(n, "peak_pressure") for n in ran],
        "change_area": [change(n, "area") for n in ran],
        "first_invalid": len(runs) - len(valid),
        "first_vs_ref": [100 * abs(orders[n]["1"]["approach"][-1] / orders[n]["reference"]["approach"][-1] - 1)
                         for n in valid],
        "zero_vs_ref": [100 * abs(runs[n]["orders"]["0"]["approach"][-1] / orders[n]["reference"]["approach"][-1] - 1)
                        for n in ran],
        "first_estimate": [100 * orders[n]["1"]["error_estimate"] for n in valid],
        "first_doubtful": sum(orders[n]["1"]["error_estimate"] > first_order.ACCURACY_WARN for n in valid),
        "knee_change": change("knee, standing", "approach") if "knee, standing" in ran else None,
        "oa_change": change("OA knee, standing", "approach") if "OA knee, standing" in ran else None,
        "hip_change": change("hip, standing", "approach") if "hip, standing" in ran else None,
    }
