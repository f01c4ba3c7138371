"""The linear biphasic peer (cartilage.studies.biphasic): the exact confined-compression series against an
independent finite-difference solution (no NGSolve needed), the stored data against the series and the thin-layer
closed form, and, when NGSolve is installed (requirements-fe.txt), a coarse recompute of the creep validation."""

import math

import numpy as np
import pytest

from cartilage import physical, store
from cartilage.studies import biphasic as bp
from cartilage.studies.biphasic import exact

try:
    ROWS, CONTACT, CHECKS = bp.load()
except store.StoredDataError as error:  # only while the data set is first computed
    if "missing" not in error.problem:
        raise
    ROWS, CONTACT, CHECKS = [], [], {}

T = np.array(bp.CREEP_TIMES)


def test_creep_series_against_finite_differences():
    """The creep series against finite differences on 400 cells with 3000 graded Crank-Nicolson steps: 1e-4 (the
    FD error measured at 1.4e-5; the series is truncated far below)."""
    fd = exact.finite_difference("creep", T, nz=400, steps=3000)
    assert np.max(np.abs(fd - exact.creep(T))) < 1e-4


def test_creep_series_limits():
    """Early times: U ~ 2 sqrt(t / pi) (a semi-infinite column); late: 1 - 8/pi^2 exp(-pi^2 t/4)."""
    assert exact.creep(1e-4) == pytest.approx(2 * math.sqrt(1e-4 / math.pi), rel=1e-6)
    assert exact.creep(3.0) == pytest.approx(1 - 8 / math.pi**2 * math.exp(-math.pi**2 * 3 / 4), rel=1e-12)


@pytest.mark.parametrize("t0", [0.0, bp.RAMP_TIME])
def test_relaxation_series_against_finite_differences(t0):
    """Step (t0 = 0) and ramp relaxation series against finite differences: 2e-3 relative (the FD's top stress is
    a one-sided difference on 400 cells; its error measured at 1.2e-3; at t = 1e-3 after a step the stress is 18
    times its equilibrium)."""
    fd = exact.finite_difference("relaxation", T, nz=400, steps=3000, t0=t0)
    series = exact.step_relaxation(T) if t0 == 0 else exact.ramp_relaxation(T, t0)
    assert np.max(np.abs(fd / series - 1)) < 2e-3


def test_ramp_relaxation_peak_and_limit():
    """Mow et al. 1980: the peak at t0 tends to 1 + tau/(3 t0) for t0 >> tau; after the ramp the stress relaxes to 1."""
    # the series is truncated after TERMS = 4000 terms: sum_{n > N} 1/n^2 ~ 1/N leaves 1e-6 here
    assert exact.ramp_relaxation(50.0, 50.0) == pytest.approx(1 + 1 / (3 * 50.0), rel=1e-5)
    assert exact.ramp_relaxation(20.0, 0.5) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.skipif(not ROWS, reason="book/data/biphasic-validation.csv not computed")
def test_stored_validation_matches_the_series():
    """The stored FE (32 elements graded through the height, 240 BDF2 steps) against the series: 2e-3 of the
    equilibrium value at every time (measured: the largest error is in the stored convergence checks)."""
    for test, series in (("creep", exact.creep(T)), ("relaxation-ramp", exact.ramp_relaxation(T, bp.RAMP_TIME))):
        rows = [r for r in ROWS if r["test"] == test]
        assert [r["t_over_tau"] for r in rows] == pytest.approx(list(T))
        assert [r["exact"] for r in rows] == pytest.approx(list(series), rel=1e-9)
        assert max(abs(r["fe"] - r["exact"]) for r in rows) < 2e-3
    assert {"test", "t_over_tau", "fe", "exact", "ramp_time_over_tau"} <= set(ROWS[0])


@pytest.mark.skipif(not ROWS, reason="book/data/biphasic-checks.json not computed")
def test_stored_convergence_orders():
    """Backward Euler is first order in the step and BDF2 second (observed orders between the two finest step
    counts at the finest mesh: above 0.8 and 1.6)."""
    conv = CHECKS["convergence"]
    assert conv["creep/be"]["order_in_steps"][-1] > 0.8
    assert conv["creep/bdf2"]["order_in_steps"][-1] > 1.6


@pytest.mark.skipif(not CONTACT, reason="book/data/biphasic-contact.csv not computed")
def test_thin_layer_column_is_the_closed_form():
    """The stored thin-layer columns against the zero-order closed form in the FE's units (h = mu_s = k = 1):
    a^6 = 32 F R h^3 (1 + chi t) / (pi mu_s), delta = a^2 / (4 R), P(0, 0+) = A m a^4 / 16."""
    for row in CONTACT:
        info = bp.thin_layer(row["h_over_a"], [0.0])
        F, R = info["F"], info["R"]
        a = (32 * F * R * (1 + row["t_over_Tc"]) / math.pi) ** (1 / 6)
        assert row["a_thin"] == pytest.approx(a, rel=1e-6)
        assert row["delta_thin"] == pytest.approx(a**2 / (4 * R), rel=1e-6)
        if row["t_over_Tc"] == 0:
            assert row["a_thin"] == pytest.approx(1 / row["h_over_a"], rel=1e-9)
            assert row["p0_thin"] == pytest.approx(3 / (2 * R) * a**4 / 16, rel=1e-6)


def test_two_identical_layers_have_the_single_layers_rate():
    """The library's chi of two identical layers is the single layer's 3 mu_s k / h^2 (what the FE of one layer
    against a rigid plane measures, by symmetry); chi_printed is twice that."""
    layer = physical.Layer(thickness=1e-3, shear_modulus=5e5, permeability=1e-15)
    one = physical.Joint(layers=(layer, physical.Layer.rigid()), radii=((math.inf, math.inf), (1.0, 1.0)))
    two = physical.Joint(layers=(layer, layer), radii=((1.0, 1.0), (1.0, 1.0)))
    rate = 3 * 5e5 * 1e-15 / 1e-6
    assert one.chi == pytest.approx(rate) and two.chi == pytest.approx(rate)
    assert two.chi_printed == pytest.approx(2 * rate)


@pytest.mark.skipif(not CHECKS, reason="book/data/biphasic-checks.json not computed")
def test_stored_creep_rates_follow_from_the_stored_histories():
    """The stored creep rates are what creep_time gives on the stored approach histories (0 <= t <= 3 T_c), and the
    library's rate there is 3 mu_s k / h^2 = 3 in the FE's units."""
    for rate in CHECKS["creep_rates"]:
        hist = rate["history"]
        t, delta = np.asarray(hist["t"]), np.asarray(hist["delta"])
        keep = t <= 3.0 / bp.CHI + 1e-12
        fit = bp.creep_time(t[keep], delta[keep])
        assert fit["chi_fit"] == pytest.approx(rate["chi_fit"], rel=1e-9)
        assert fit["t_double"] == pytest.approx(rate["t_double"], rel=1e-9)
        assert rate["chi_library"] == pytest.approx(3.0, rel=1e-9)


def _checks_rows(label):
    return next(v for v in CHECKS["contact_checks"] if v["label"] == label)["rows"]


@pytest.mark.skipif(not CHECKS, reason="book/data/biphasic-checks.json not computed")
def test_undrained_approach_is_converged():
    """What is converged: the undrained approach delta(0+) (an incompressible elastic solve, independent of the time
    steps by construction) agrees between the lateral meshes nr = 60, 120 and the penalties 300, 1200 to 0.2 %
    (measured 0.06 %; 4, 8, 16 elements through the thickness agree to 0.1 %)."""
    main = [r for r in CONTACT if r["h_over_a"] == 0.15 and r["t_over_Tc"] == 0][0]["delta_fe"]
    for label in ("nr 60", "nr 60, first step 1e-6", "nr 60, penalty x4"):
        assert _checks_rows(label)[0]["delta_fe"] == pytest.approx(main, rel=2e-3)


@pytest.mark.skipif(not CHECKS, reason="book/data/biphasic-checks.json not computed")
def test_fe_creeps_faster_than_the_library_rate():
    """What the convergence study supports (not a converged rate): at h/a = 0.15 the time to (delta/delta0)^3 = 2
    moved 0.26 -> 0.46 -> 0.49 T_c over nr = 30, 60, 120 and by < 0.05 T_c with the first step (1e-6) or the penalty
    (x4): the FE reaches it before 0.7 T_c, i.e. it creeps at least 1.4 times faster than chi = 3 (the library's
    zero order gives 1 T_c). The same holds at h/a = 0.05 (stored run). The lateral ladder is monotone."""
    for rate in CHECKS["creep_rates"]:
        assert rate["t_double"] * bp.CHI < 0.7
    ladder = [CHECKS["contact_checks"][i]["t_double"] for i in (0, 1)]
    main = [r for r in CHECKS["creep_rates"] if r["h_over_a"] == 0.15][0]["t_double"]
    assert ladder[0] < ladder[1] < main * 1.02


@pytest.mark.skipif(bool(bp.available()), reason=bp.available() or "NGSolve is installed")
def test_coarse_creep_recompute_against_the_series():
    """16 elements, 120 BDF2 steps (about a second): within 3e-3 of the exact series at every stored time (the
    convergence checks give about 1e-3 for this discretisation), and, with backward Euler, first order: doubling
    the steps halves the error to within 30 %."""
    from cartilage.studies.biphasic.solver import confined

    fe = confined("creep", T, nz=16, steps=120, scheme="bdf2", first=1e-6)["fe"]
    assert np.max(np.abs(fe - exact.creep(T))) < 3e-3
    e = [np.max(np.abs(confined("creep", T, nz=32, steps=n, scheme="be", first=1e-6)["fe"] - exact.creep(T)))
         for n in (60, 120)]
    assert e[0] / e[1] == pytest.approx(2.0, rel=0.3)


def _history(top, h_over_a):
    rows = [r for r in CONTACT if r["top"] == top and r["h_over_a"] == h_over_a]
    return np.array([r["delta_fe"] for r in rows]) / rows[0]["delta_fe"], np.array([r["t_over_Tc"] for r in rows])


@pytest.mark.skipif(not CONTACT, reason="book/data/biphasic-contact.csv not computed")
def test_sealed_top_creeps_at_the_librarys_rate_not_the_printed_one():
    """With the top sealed (the thin-layer model's own condition: no fluid leaves the zone), the FE approach follows
    the library's zero order, (delta/delta0)^3 = 1 + chi t with chi = 3 mu_s k / h^2: within 3 % at h/a = 0.05
    (ten times the 0.32 % measured) at every stored time up to 3 T_c. The printed rate of two identical layers
    (twice chi; by symmetry each is one layer against this rigid plane) predicts 1.913 at 3 T_c: 16-17 % above the
    FE at both h/a."""
    for h_over_a in bp.H_OVER_A:
        fe, t = _history("sealed", h_over_a)
        library, printed = (1 + t) ** (1 / 3), (1 + 2 * t) ** (1 / 3)  # chi t = t / T_c
        if h_over_a == 0.05:
            assert np.max(np.abs(fe / library - 1)) < 0.03
        assert printed[-1] / fe[-1] - 1 > 0.15
    for rate in CHECKS.get("creep_rates_sealed", []):
        assert rate["chi_fit"] == pytest.approx(bp.CHI, rel=0.1)  # measured 3.04 and 3.26


@pytest.mark.skipif(not CONTACT, reason="book/data/biphasic-contact.csv not computed")
def test_free_draining_top_creeps_faster_than_the_sealed_one():
    """The cause of the faster creep: with a free-draining top, fluid leaves through the surface beside the contact
    edge, which the thin-layer model excludes. At 3 T_c the approach over its undrained value is 26 % larger than
    with the top sealed (2.00 against 1.59 at h/a = 0.05; 1.85 on an edge refined four times, so more than 10 %
    whatever the edge's resolution), while the undrained instant is the same run for both."""
    for h_over_a in bp.H_OVER_A:
        drained, _ = _history("free-draining", h_over_a)
        sealed, _ = _history("sealed", h_over_a)
        assert drained[-1] / sealed[-1] > 1.1
        rows = [r for r in CONTACT if r["h_over_a"] == h_over_a and r["t_over_Tc"] == 0]
        assert rows[0]["delta_fe"] == pytest.approx(rows[1]["delta_fe"], rel=1e-9)


# ---------------------------------------------------------------- the two-layer cases (data set biphasic-cases)

from cartilage.studies.biphasic import creep  # noqa: E402

try:
    CASE_ROWS, CASE_RECORDS = creep.load()
except store.StoredDataError as error:  # only while the data set is first computed
    if "missing" not in error.problem:
        raise
    CASE_ROWS, CASE_RECORDS = [], {}


def test_two_layer_rates_by_hand():
    """chi = (h1 k1 + h2 k2) / (h1^3/(3 mu1) + h2^3/(3 mu2)) and the printed 3 mu1 k1/h1^2 + 3 mu2 k2/h2^2, by hand
    for the unequal pair (0.5, 2, 0.5) against (1, 1, 1): (1 + 0.25) / (1/3 + 1/48) = 60/17 and 3 + 12 = 15."""
    z = creep.zero_order_case("unequal", 0.05)
    assert z["chi"] == pytest.approx(60 / 17, rel=1e-12)
    assert z["chi_printed"] == pytest.approx(15.0, rel=1e-12)
    thin = creep.thin_layer(creep.LAYER2, 0.05, [0.0])
    assert thin["chi"] == pytest.approx(60 / 17, rel=1e-9)  # physical.Joint's chi, in the FE's units
    assert thin["chi_printed"] == pytest.approx(15.0, rel=1e-9)


@pytest.mark.parametrize("case", list(creep.CASES))
def test_thin_layer_reference_is_the_closed_form(case):
    """The zero order of each case, through physical.solve, against the closed form in the FE's units: a step force
    gives a^6 = 96 R F (1 + t/T_c) / (pi m) and delta = a^2 / (4R) (``b_0(t)``, ``delta_0`` with e1 = e2 = 1); a ramp
    to F at T_c gives K F = F (t/T_c + t^2 / (2 T_c^2)) during the ramp and F (1 + t/T_c - 1/2) after it."""
    layer2, ramp = creep.CASES[case]
    z = creep.zero_order_case(case, 0.05)
    t = np.array([0.1, 0.5, 1.0, 3.0])
    thin = creep.thin_layer(layer2, 0.05, t, ramp)
    if ramp == 0:
        KF = 1 + t
    else:
        KF = np.where(t <= ramp, t / ramp + t**2 / (2 * ramp), 1 + t - ramp / 2)
    a = (96 * z["R"] * z["F"] * KF / (math.pi * z["m"])) ** (1 / 6)
    assert thin["a"] == pytest.approx(a, rel=1e-5)
    assert thin["delta"] == pytest.approx(a**2 / (4 * z["R"]), rel=1e-5)


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_stored_cases_thin_layer_columns():
    """The stored zero-order columns are what thin_layer gives now (the FE columns are the store's)."""
    for case in creep.CASES:
        for sel in ([r for r in CASE_ROWS if r["case"] == case and r["top"] == top and r["h_over_a"] == h]
                    for top in ("free-draining", "sealed") for h in creep.H_OVER_A):
            if not sel:
                continue
            layer2, ramp = creep.CASES[case]
            thin = creep.thin_layer(layer2, sel[0]["h_over_a"], [r["t_over_Tc"] for r in sel], ramp)
            assert [r["delta_thin"] for r in sel] == pytest.approx(list(thin["delta"]), rel=1e-9)
            assert [r["a_thin"] for r in sel] == pytest.approx(list(thin["a"]), rel=1e-9)


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_two_identical_layers_are_one_layer_against_a_rigid_plane():
    """The mid-plane symmetry: the two-layer solver's identical pair against the one-layer solver with twice the
    radius, sealed, h/a = 0.15: the approach twice the one layer's to 1e-3 (measured 2.4e-5, Newton's and the
    penalty's differences)."""
    sym = CASE_RECORDS["symmetry"]
    assert sym["delta"] < 1e-3 and sym["a"] < 1e-3


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_sealed_cases_creep_at_the_librarys_rate():
    """With the surfaces sealed outside the zone (the thin-layer model's assumption) the FE approach's fitted rate is
    the library's chi to 15 % (measured: see the chapter) for identical and unequal layers at both h/a, and, for the
    unequal pair, far from the printed sum (4.25 times chi): the FE approach at 3 T_c over its value at 0+ is within
    5 % of the library's 4^(1/3) and at least 25 % below the printed 13.75^(1/3)."""
    for e in creep.summary(CASE_ROWS, CASE_RECORDS)["runs"]:
        if e["top"] == "sealed" and e["rate"] is not None:
            assert e["rate"] == pytest.approx(1.0, rel=0.15), e
    for h in creep.H_OVER_A:
        sel = creep.select(CASE_ROWS, "unequal", h, "sealed")
        ratio = sel[-1]["delta_fe"] / sel[0]["delta_fe"]
        assert ratio == pytest.approx(4 ** (1 / 3), rel=0.05)
        assert ratio < 0.75 * (1 + 3 * 15 * 17 / 60) ** (1 / 3)


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_free_draining_cases_creep_faster_than_sealed():
    """Free-draining surfaces beside the zone: the approach at 3 T_c over its value at 0+ exceeds the sealed run's by
    more than 10 % in every step case (the lateral ladder bounds the mesh's part at about 2 %), and the undrained
    instant is the same for both (the same elastic solve)."""
    for case in ("identical", "unequal"):
        for h in creep.H_OVER_A:
            free, sealed = (creep.select(CASE_ROWS, case, h, top) for top in ("free-draining", "sealed"))
            assert free[0]["delta_fe"] == pytest.approx(sealed[0]["delta_fe"], rel=1e-6)
            assert free[-1]["delta_fe"] / sealed[-1]["delta_fe"] > 1.1


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_stored_case_rates_follow_from_the_histories():
    """The stored rates are creep_time of the stored histories (t <= 3 T_c, over T_c), and the ramp runs have none."""
    for rec in CASE_RECORDS["runs"]:
        if creep.CASES[rec["case"]][1] > 0:
            assert "chi_fit" not in rec
            continue
        Tc = 1 / rec["chi_library"]
        t, delta = np.asarray(rec["history"]["t"]) / Tc, np.asarray(rec["history"]["delta"])
        keep = t <= 3 * (1 + 1e-9)
        assert bp.creep_time(t[keep], delta[keep], start=0.1)["chi_fit"] == pytest.approx(rec["chi_fit"], rel=1e-9)


@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_ladder_of_the_free_draining_contact_converges():
    """The lateral ladder (one layer, h/a = 0.15, free-draining): the approach at 3 T_c over 0+ falls monotonically as
    the element halves from 0.36 h to 0.023 h, the steps shrinking (0.085, 0.053, 0.034, 0.008): the stored 0.09 h is
    within 3 % of the finest. Twice the time steps move it by < 1 %."""
    lad = {e["label"]: e for e in bp.ladder(CHECKS, CONTACT)}
    chain = [lad[k]["ratio"] for k in ("nr 30", "nr 60", "stored (nr 120)", "nr 240", "nr 480")]
    assert all(a > b for a, b in zip(chain, chain[1:-1], strict=False))
    assert chain[2] / chain[4] - 1 < 0.03
    assert abs(lad["steps 48"]["ratio"] / lad["stored (nr 120)"]["ratio"] - 1) < 0.01


@pytest.mark.skipif(bool(bp.available()), reason=bp.available() or "NGSolve is installed")
@pytest.mark.skipif(not CASE_ROWS, reason="book/data/biphasic-cases.csv not computed")
def test_coarse_sealed_case_recompute_against_the_store():
    """Two identical layers at h/a = 0.15, sealed, on lateral elements twice the stored size (0.18 h, about half a
    minute): the approach within 1e-3 of the stored run's at every reported time (measured 6e-5). The contact radius
    is not compared: it is read where the contact pressure vanishes and moves by up to one element (0.18 h)."""
    rows, _ = creep.run("identical", 0.15, False, {"element": 0.18})
    stored = creep.select(CASE_ROWS, "identical", 0.15, "sealed")
    assert [r["delta_fe"] for r in rows] == pytest.approx([r["delta_fe"] for r in stored], rel=1e-3)
