"""The linear biphasic peer (cartilage.studies.biphasic): the exact confined-compression series against an
independent finite-difference solution (no NGSolve needed), the stored data against the series and the thin-layer
closed form, and, when NGSolve is installed (requirements-fe.txt), a coarse recompute of the creep validation."""

import math

import numpy as np
import pytest

from cartilage import physical
from cartilage.studies import biphasic as bp
from cartilage.studies.biphasic import exact

try:
    ROWS, CONTACT, CHECKS = bp.load()
except FileNotFoundError:  # only while the data set is first computed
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
