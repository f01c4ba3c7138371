"""The stored preset runs (book/data/presets.json) are what the code computes, every preset at every stored order;
and each preset is checked against its anatomy and the model's limits (cartilage.studies.presets)."""

import os
import pathlib
import random
import warnings

import numpy as np
import pytest

from cartilage import StepLoad, first_order, physical, store
from cartilage.studies import presets

#: the fine reference (48 nodes) of every preset takes 50 s: each run recomputes two, drawn with this seed
SAMPLE_SEED = int(os.environ.get("SAMPLE_SEED", random.SystemRandom().randrange(10**6)))


@pytest.fixture(scope="module")
def stored():
    return presets.load()


def test_inputs_are_recorded(stored):
    assert stored["command"] == store.command("presets")
    assert stored["settings"] == presets.SETTINGS
    assert stored["tangential_sign"] == physical.TANGENTIAL_SIGN
    assert stored["readings"] == list(presets.READINGS)
    assert stored["supported"] == physical.DEFAULT_KINEMATICS == "none"
    assert set(presets.READINGS) == set(physical.KINEMATICS) - {"none"}  # every reading with a term, side by side
    assert list(stored["presets"]) == list(presets.PRESETS)


def _runs(record):
    """(label, order's run) of a preset's stored or fresh record: order 0, then each reading's orders."""
    yield "0", record["orders"].get("0")
    for reading, orders in record["readings"].items():
        for key, o in orders.items():
            yield f"{reading} {key}", o


def _compare(fresh, old, name):
    """Every order the fresh run computed against the stored one."""
    stored = dict(_runs(old))
    for label, o in _runs(fresh):
        if o is None:
            continue
        assert ("error" in o) == ("error" in stored[label]), (name, label)
        if "error" in o:
            assert o["error"] == stored[label]["error"], (name, label)
            continue
        for q in presets.QUANTITIES:
            # the same code and settings: equal up to the first-order solver's tolerance (1e-10); measured 0 here,
            # 2e-13 after a change of machine
            np.testing.assert_allclose(o[q], stored[label][q], rtol=1e-8, atol=0, err_msg=f"{name} {label} {q}")
        assert [f["name"] for f in o["validity"]] == [f["name"] for f in stored[label]["validity"]], (name, label)


@pytest.mark.parametrize("name", list(presets.PRESETS))
def test_every_stored_preset_is_recomputed(stored, name):
    """Order 0 and, in every reading, order 1 and the coarse reference of every preset, with the stored settings."""
    fresh = presets.run(name, dict(presets.SETTINGS), orders=("0", "1", "reference_coarse"))
    old = stored["presets"][name]["tangential"]
    assert list(fresh["tangential"]) == list(old) == list(presets.READINGS)
    for reading, weights in fresh["tangential"].items():  # closed forms of the joint: round-off only
        assert weights == pytest.approx(old[reading], rel=1e-12), (name, reading)
    _compare(fresh, stored["presets"][name], name)


def test_a_sample_of_the_fine_reference_is_recomputed(stored):
    draw = random.Random(SAMPLE_SEED)
    sample = [(name, draw.choice(presets.READINGS)) for name in draw.sample(list(presets.PRESETS), 2)]
    print(f"fine reference recomputed for {sample} (SAMPLE_SEED={SAMPLE_SEED} repeats this draw)")
    for name, reading in sample:
        fresh = presets.run(name, dict(presets.SETTINGS), orders=("reference",), readings=(reading,))
        _compare(fresh, stored["presets"][name], f"{name} (SAMPLE_SEED={SAMPLE_SEED})")


def test_the_reference_is_converged_in_the_grid(stored):
    """32 against 48 nodes per semi-axis: the approach and peak pressure agree to 2.4e-4 in every preset and reading
    (measured); the chapter's conclusions are in per cent."""
    for name, run in stored["presets"].items():
        for reading, o in run["readings"].items():
            if "error" in o["reference"]:
                continue
            for q in ("approach", "peak_pressure"):
                fine, coarse = o["reference"][q][-1], o["reference_coarse"][q][-1]
                assert coarse == pytest.approx(fine, rel=3e-3), (name, reading, q)


def test_every_preset_is_flagged_with_its_reasons(stored):
    """No preset lies inside the model: each has at least one reason in words, and the knees' zones are wider than
    the medial plateau (52-59 mm against 26.7 mm)."""
    for name in presets.PRESETS:
        reasons = presets.anatomy(name, stored["presets"][name])
        assert reasons, name
        if "knee" in name:
            assert any("medial tibial plateau" in r for r in reasons), name


@pytest.mark.parametrize("name", ["knee, standing", "hip, standing", "ankle, standing"])
def test_the_force_window_is_where_the_limits_bind(name):
    """window() from the zero-order scaling laws (b ~ F^(1/6), strain ~ F^(1/3)) against physical.solve at its two
    bounds: at F_low the thickness ratio h/b is its limit, at F_high the binding upper limit is reached (1e-10,
    the scaling is exact at zero order)."""
    joint = presets.PRESETS[name][0]
    low, high = presets.window(name)
    assert low > high  # no force keeps these presets inside the model
    limits = {L.name: L.limit for L in physical.LIMITS}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", physical.ValidityWarning)
        at_low = physical.solve(joint, StepLoad(low), [0.0])
        at_high = physical.solve(joint, StepLoad(high), [0.0])
    r_low = physical.ratios(joint, at_low.t, at_low.semi_axes, at_low.strain)
    assert r_low["thickness_over_zone"][0] == pytest.approx(limits["thickness_over_zone"], rel=1e-10)
    r_high = physical.ratios(joint, at_high.t, at_high.semi_axes, at_high.strain)
    surface = presets.SURFACES[name.split(",")[0]][0]
    along = at_high.semi_axes[0][::-1] if joint.swapped else at_high.semi_axes[0]
    reached = [r_high["zone_over_radius"][0] / limits["zone_over_radius"], r_high["strain"][0] / limits["strain"]]
    reached += [zone / half for zone, half in zip(along, surface, strict=True) if half is not None]
    assert max(reached) == pytest.approx(1.0, rel=1e-10)


def test_the_summary_the_chapter_cites(stored):
    """presets.summary against routes of its own: the creep times from the joints' chi (1/chi in minutes, not the
    stored groups), the strain of the knee from its approach and thicknesses."""
    for reading in presets.READINGS:
        s = presets.summary(stored["presets"], reading=reading)
        creep = [1 / joint.chi / 60 for joint, *_ in presets.PRESETS.values()]
        assert s["creep"] == pytest.approx(creep, rel=1e-12)
        knee = stored["presets"]["knee, standing"]
        assert s["knee_strain"] == pytest.approx(knee["orders"]["0"]["approach"][-1] / (2.15e-3 + 2.25e-3), rel=1e-12)
        assert s["first_invalid"] == sum("error" in run["readings"][reading]["1"] for run in stored["presets"].values())
        # eps_hat from the joints themselves, in the reading: eps mu^(2/3) F^(1/3), F the load's largest value
        eps_hat = [abs(joint.tangential_term(reading)[0] * joint.mu ** (2 / 3) * float(load.F_nodes.max()) ** (1 / 3))
                   for joint, load, *_ in presets.PRESETS.values() if joint.tangential_term(reading)[1] is not None]
        assert s["eps_hat"] == pytest.approx(eps_hat, rel=1e-12)
    with pytest.raises(ValueError, match="reading = 'none' is not one of the stored readings"):
        presets.summary(stored["presets"], reading="none")


def test_every_preset_has_a_first_order_solution_whose_error_the_estimate_gives(stored):
    """Since the zone is refused as unbounded only where the correction closes the gap, every preset has a first-order
    solution in every reading (the knees were refused before). Its estimated error (error_estimate) against its
    actual error, the difference from the stored reference in the approach at the last reported time, where that
    difference is resolved (at least 10 times the reference's own change from 32 to 48 nodes; the hip in the
    consistent reading, |eps_hat| < 0.06, is not): measured 0.70 (the OA knee walking, as printed, |eps_hat| = 0.82:
    estimated 4.2 %, actual 5.9 %, the estimate is not a bound at large |eps_hat|) to 3.2 (the ankle standing,
    horizontal) times; asserted within [0.5, 4]. And the library's warning (ACCURACY_WARN) is never missed: no
    preset's actual error is above it while its estimate is below."""
    resolved = 0
    for name, run in stored["presets"].items():
        for reading, o in run["readings"].items():
            first, ref, coarse = o["1"], o["reference"], o["reference_coarse"]
            assert "error" not in first, (name, reading)
            actual = abs(first["approach"][-1] / ref["approach"][-1] - 1)
            grid = abs(coarse["approach"][-1] / ref["approach"][-1] - 1)
            assert not (actual > first_order.ACCURACY_WARN > first["error_estimate"]), (name, reading)
            if actual > 10 * grid:
                resolved += 1
                assert 0.5 < first["error_estimate"] / actual < 4, (name, reading)
    assert resolved >= len(stored["presets"]) * len(presets.READINGS) // 2  # the check is not vacuous


def _glued(notebook):
    """The values a stored chapter glues (myst_nb's glue: the scrapbook name and its text)."""
    import ast
    import json

    cells = json.loads((pathlib.Path(__file__).parents[1] / "book" / notebook).read_text())["cells"]
    return {o["metadata"]["scrapbook"]["name"]: ast.literal_eval(o["data"]["application/papermill.record/text/plain"])
            for c in cells if c["cell_type"] == "code" for o in c.get("outputs", [])
            if "scrapbook" in o.get("metadata", {})}


def _by_reading(stored):
    """What a glued key's ``what`` names, for each stored reading: numbers of presets.summary and tangential_changes."""
    out = {}
    for r in presets.READINGS:
        s, t = presets.summary(stored["presets"], reading=r), presets.tangential_changes(stored["presets"], reading=r)
        ran = [c for c in t.values() if c is not None]
        out[r] = {"eps_hat": s["eps_hat"], "delta": s["change_approach"], "peak": s["change_peak"],
                  "area": [abs(v) for v in s["change_area"]], "zero_ref": s["zero_vs_ref"],
                  "first_ref": s["first_vs_ref"], "est": s["first_estimate"], "doubtful": s["first_doubtful"],
                  "est_doubtful": [e for e in s["first_estimate"] if e > 100 * first_order.ACCURACY_WARN],
                  "knee_change": s["knee_change"], "oa_change": s["oa_change"], "hip_change": s["hip_change"],
                  "tang_app": [abs(c["approach"]) for c in ran], "tang_area": [abs(c["area"]) for c in ran],
                  "knee_tang_peak": t["knee, standing"]["peak_pressure"], "knee_tang_area": t["knee, standing"]["area"]}
    return out


#: the chapters that read the presets' stored runs (their code calls presets.load, summary or tangential_changes)
CHAPTERS = sorted(p.name for p in (pathlib.Path(__file__).parents[1] / "book").glob("*.ipynb")
                  if any(f"presets.{f}(" in p.read_text() for f in ("load", "summary", "tangential_changes")))


@pytest.mark.parametrize("notebook", CHAPTERS)
def test_a_chapter_cites_each_reading_by_its_name(stored, notebook):
    """Every number a chapter that reads the presets' runs glues under a reading's name (``delta_printed_min``,
    ``knee_change_printed``, ...: what, the reading, then min or max or nothing) is that reading's, recomputed here
    from the stored runs as a number and compared to the printed digits (half a unit of the last printed digit): a
    chapter whose text names one reading cannot show another's numbers. The readings' numbers differ by far more than
    that (the horizontal reading's change of the approach has the other sign). A key whose ``what`` is not defined in
    _by_reading fails, so that a new one is defined, not skipped. The joints chapter also glues ``first_ref_*``
    for all readings at once: the extremes over all of them."""
    assert "joints.ipynb" in CHAPTERS  # the selection finds the chapter that tabulates the presets
    names = {"printed": "as printed", "consistent": "consistent", "horizontal": "horizontal"}
    glued = _glued(notebook)
    by = _by_reading(stored)

    def check(key, text, expected):
        digits = len(text.split(".")[1]) if "." in text else 0
        assert float(text) == pytest.approx(expected, abs=0.5 * 10**-digits + 1e-12), (notebook, key, text, expected)

    for key, text in glued.items():
        parts = key.split("_")
        found = [r for r in names if r in parts]
        if not found:
            continue
        at = parts.index(found[0])
        what, end = "_".join(parts[:at]), "_".join(parts[at + 1:])
        assert what in by[names[found[0]]], f"{notebook}: {key} names a reading; define {what!r} in _by_reading"
        values = by[names[found[0]]][what]
        check(key, text, {"min": min, "max": max}[end](values) if end else values)
    if notebook == "joints.ipynb":
        assert {r for key in glued for r in names if r in key.split("_")} == set(names)  # it cites every reading
        for end, pick in (("min", min), ("max", max)):
            check(f"first_ref_{end}", glued[f"first_ref_{end}"],
                  pick(pick(b["first_ref"]) for b in by.values()))
