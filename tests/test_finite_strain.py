"""The finite-strain peer and what it says about the tangential term (cartilage.studies.finite_strain).

The stored runs (book/data/finite-strain.csv) are checked against independent sources: the ContactMechanics
comparison of the thin-layer chapter, the thin-layer closed form, the exact scale invariance of the linear problem,
and the first-order prediction derived by sympy, itself checked here against a numerical solution of its ODE. One
coarse case is recomputed when NGSolve is installed (requirements-fe.txt); without it that test is skipped.
"""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from cartilage import store
from cartilage.studies import finite_strain as fs
from cartilage.studies import thin_layer
from cartilage.symbolic.formulation import tangential_first_order

try:
    ROWS, RESULT = fs.load()
except store.StoredDataError as error:  # only while the data set is first computed
    if "missing" not in error.problem:
        raise
    ROWS, RESULT = [], {}
INDEX = {(r["case"], r["h_over_a"], r["strain"], r["model"]): r for r in ROWS}


def _shoot(a, lam, A=0.5, c=1.0, mu=0.0):
    """The axisymmetric thin-layer problem -c (p'' + p'/r) + mu p = delta - A r^2 + lam c r p' with
    p(a) = p'(a) = 0, integrated from r = a to the axis; delta from regularity (p'(0) = 0; the problem is linear in
    delta)."""
    def rhs(r, y, d):
        p, q = y
        return [q, -q / r - (d - A * r * r + lam * c * r * q - mu * p) / c]

    def slope_at_axis(d):
        sol = solve_ivp(rhs, (a, 1e-9 * a), [0.0, 0.0], args=(d,), rtol=1e-12, atol=1e-14, dense_output=True)
        return sol.y[1, -1], sol

    s0, _ = slope_at_axis(0.0)
    s1, _ = slope_at_axis(1.0)
    d = -s0 / (s1 - s0)
    _, sol = slope_at_axis(d)
    r = np.linspace(1e-9 * a, a, 4001)
    p = sol.sol(r)[0]
    force = 2 * math.pi * np.trapezoid(p * r, r)
    return d, force, p[0]


def test_the_sympy_first_order_matches_a_numerical_solution_of_its_problem():
    """tangential_first_order's coefficients (1/4, 0, 1/12 of kappa delta / (A h)) against shooting on the ODE
    with a small lambda: at equal force, the approach, radius and peak changes divided by lambda a0^2 (the
    coefficients times 2/3 and 2 ... per unit kappa delta/(A h) with lambda = 3 kappa / 2h, a0^2 = 2 delta / A)."""
    coefficients = tangential_first_order()
    assert [sp.nsimplify(coefficients[q]) for q in ("approach", "contact_radius", "peak_pressure")] == \
        [sp.Rational(1, 4), 0, sp.Rational(1, 12)]
    A, a0, lam = 0.5, 1.0, 1e-3
    d0, F0, p0 = _shoot(a0, 0.0, A)
    a = brentq(lambda x: _shoot(x, lam, A)[1] - F0, 0.9, 1.1, xtol=1e-13)
    d, _, p = _shoot(a, lam, A)
    # per unit kappa delta/(A h): lambda a0^2 = (3 kappa / 2h)(2 delta / A) = 3 kappa delta / (A h)
    unit = lam * a0**2 / 3
    # first order in lambda: the second-order remainder is ~ lam * unit; tolerance 10x that
    assert (d / d0 - 1) / unit == pytest.approx(0.25, abs=10 * lam)
    assert (a / a0 - 1) / unit == pytest.approx(0.0, abs=10 * lam)
    assert (p / p0 - 1) / unit == pytest.approx(1 / 12, abs=10 * lam)


def test_the_traction_term_matches_a_numerical_solution_of_its_problem():
    """traction_first_order's coefficients (1/16, 1/96, -1/36 of mu a0^2 / c) against shooting with a small mu."""
    from cartilage.symbolic.formulation import traction_first_order

    coefficients = traction_first_order()
    assert [sp.nsimplify(coefficients[q]) for q in ("approach", "contact_radius", "peak_pressure")] == \
        [sp.Rational(1, 16), sp.Rational(1, 96), -sp.Rational(1, 36)]
    A, a0, mu, c = 0.5, 1.0, 1e-3, 1.0
    d0, F0, p0 = _shoot(a0, 0.0, A, c)
    a = brentq(lambda x: _shoot(x, 0.0, A, c, mu)[1] - F0, 0.9, 1.1, xtol=1e-13)
    d, _, p = _shoot(a, 0.0, A, c, mu)
    unit = mu * a0**2 / c
    assert (d / d0 - 1) / unit == pytest.approx(1 / 16, abs=10 * unit)
    assert (a / a0 - 1) / unit == pytest.approx(1 / 96, abs=10 * unit)
    assert (p / p0 - 1) / unit == pytest.approx(-1 / 36, abs=10 * unit)


def test_an_inclined_traction_thins_the_layer_as_derived():
    """shear_thinning: a surface shear T adds (h^2/2 mu_s)(1/r)(r T)' to the compression (checked on T = r^2, where
    it is 3 h^2 r / 2 mu_s), and the inclined traction T = p r / R gives (h^2 / 2 mu_s R)(2 p + r p')."""
    from cartilage.symbolic.formulation import shear_thinning

    out = shear_thinning()
    s = out["symbols"]
    r, h, G, R, p, tau = s["r"], s["h"], s["mu_s"], s["R"], s["p"], s["T"]
    extra = out["compression"] - out["compression"].subs(tau, 0)
    assert sp.simplify(extra.subs(tau, r**2).doit() - 3 * h**2 * r / (2 * G)) == 0
    assert sp.simplify(out["inclined"] - h**2 / (2 * G * R) * (2 * p + r * sp.diff(p, r))) == 0


def test_the_thin_layer_closed_form_is_the_sympy_force():
    """thin_layer_solution's force (the zero-order closed form) against F = pi A a^6 / 48 c with a^2 = 2 delta / A
    and c = h^3 / 3G, from tangential_first_order's force_of_a at lambda = 0."""
    A, h, G, delta = 0.5, 0.01, 1.0, 1e-3
    expected = math.pi * A * (2 * delta / A) ** 3 / (48 * h**3 / (3 * G))
    assert thin_layer.thin_layer_solution(A, A, G, h, delta)["force"] == pytest.approx(expected, rel=1e-12)


def test_the_stored_grid_is_complete():
    """Every (case, h/a, strain, model) has a row; a run without a value at the baseline's force says why, and
    happens only at the largest strain (30 %: the edge of the stored range) and never in the linear L0 and L."""
    for case in fs.CASES:
        for hoa in fs.H_OVER_A:
            for strain in fs.STRAINS:
                for model in fs.MODELS:
                    assert (case, hoa, strain, model) in INDEX
    assert RESULT["library"].startswith("NGSolve")
    for row in fs.failures(ROWS):
        assert row["strain"] == max(fs.STRAINS) and row["model"] not in ("linear-normal", "linear")
        assert row["status"] and math.isnan(row["approach_equal_force"])


def test_case_P_linear_agrees_with_contact_mechanics():
    """Case P (L0 and L coincide on a flat base) against the stored ContactMechanics layer (e1 = 1, same h/b):
    the FE's penalty and mesh errors, from the stored refinement checks, bound the disagreement (10x)."""
    peer = {r["h_over_b"]: r["force_ratio"] for r in thin_layer.load()[0] if r["e1"] == 1.0}
    refinement = [r for r in RESULT["refinement"] if r["case"] == "P" and r["model"] == "linear-normal"]
    stored = INDEX[("P", 0.1, 0.1, "linear-normal")]["force_ratio_thin"]
    fe_error = max(abs(r["force_ratio_thin"] - stored) for r in refinement)
    assert fe_error > 0
    for hoa in fs.H_OVER_A:
        ours = INDEX[("P", hoa, 0.1, "linear-normal")]["force_ratio_thin"]
        assert ours == pytest.approx(peer[hoa], abs=10 * fe_error + 1e-3), hoa


def test_the_linear_problem_of_case_P_is_scale_invariant():
    """On a flat base the linear problem at fixed h/a depends on nothing else: force_ratio_thin is the same at
    every strain (the mesh scales with it), up to Newton's tolerance."""
    for hoa in fs.H_OVER_A:
        for model in ("linear-normal", "linear"):
            values = [INDEX[("P", hoa, s, model)]["force_ratio_thin"] for s in fs.STRAINS]
            assert max(values) - min(values) < 1e-5 * values[0], (hoa, model, values)


def test_the_thin_layer_limit():
    """The linear FE tends to the thin-layer closed form as h/a -> 0: |F/F_thin - 1| falls by at least 3 from
    h/a = 0.2 to 0.1 and again to 0.05 (ContactMechanics: 0.64, 0.18, 0.049)."""
    for case in fs.CASES:
        errors = [abs(INDEX[(case, hoa, 0.01, "linear-normal")]["force_ratio_thin"] - 1) for hoa in (0.2, 0.1, 0.05)]
        assert errors[0] > 3 * errors[1] > 9 * errors[2], (case, errors)


def test_finite_strain_tends_to_linear_as_the_strain_vanishes():
    """(N) -> (L0) as the strain -> 0, linearly: the change of approach at equal force over the strain varies by
    less than a factor 1.5 between strains 0.01 and 0.03 (a first-order effect), for every model and case."""
    for model in ("linear-exact-gap", "neo-hookean", "mooney-rivlin"):
        entries = {(e["case"], e["h_over_a"], e["strain"]): e for e in fs.changes(ROWS, model)}
        for case in fs.CASES:
            for hoa in fs.H_OVER_A:
                small, larger = entries[(case, hoa, 0.01)]["approach"], entries[(case, hoa, 0.03)]["approach"]
                assert abs(small) < 0.05
                assert abs(larger) < 3 * 1.5 * abs(small) + 3e-4, (model, case, hoa, small, larger)


def test_the_exact_gap_is_predicted_by_kinematics_and_traction_together():
    """The contact geometry alone (LG against L0) at 1 % strain: the complete first order ("with traction": three
    quarters of the strain in the approach at equal force) within 10 % at every h/a (measured: at most 3.4 %, at
    h/a = 0.2; a tenth of the 50 % by which the kinematic term alone misses); the kinematic term alone
    ("consistent", half the strain) is a third too small at every h/a, the printed term predicts 0 for case P and
    the horizontal reading the wrong sign for case S."""
    entries = {(e["case"], e["h_over_a"], e["strain"]): e for e in fs.changes(ROWS, "linear-exact-gap")}
    for case in fs.CASES:
        misfit = [abs(entries[(case, hoa, 0.01)]["approach"] / entries[(case, hoa, 0.01)]["with traction"] - 1)
                  for hoa in fs.H_OVER_A]
        assert max(misfit) < 0.1, (case, misfit)
        for hoa in fs.H_OVER_A:
            e = entries[(case, hoa, 0.01)]
            assert e["approach"] > 1.2 * e["consistent"] > 0, (case, hoa, e)
    assert entries[("P", 0.05, 0.01)]["as printed"] == 0.0
    assert entries[("S", 0.05, 0.01)]["horizontal"] < 0


def test_the_refinement_does_not_move_the_changes():
    """Mesh level + 1 and penalty x 4 move the change of approach at equal force (h/a = 0.1, strain 0.1) by less
    than a tenth of the neo-Hookean-to-Mooney-Rivlin spread, the smallest effect the chapter reads off."""
    base = {(r["case"], r["model"]): r for r in ROWS if r["h_over_a"] == 0.1 and r["strain"] == 0.1}

    def change(rows, case, model):
        by = {r["model"]: r for r in rows if r["case"] == case}
        return by[model]["approach_equal_force"] / by[fs.BASELINE]["approach"] - 1

    chosen = [r for r in ROWS if r["h_over_a"] == 0.1 and r["strain"] == 0.1]
    spread = abs(change(chosen, "P", "neo-hookean") - change(chosen, "P", "mooney-rivlin"))
    compared = 0
    for variation in _variations():
        for (case, model), _ in base.items():
            ok = {r["model"] for r in variation if r["case"] == case and r["status"] == "ok"}
            if model not in ok:
                continue  # a refinement that did not reach the force (its status says why)
            moved = abs(change(variation, case, model) - change(chosen, case, model))
            assert moved < 0.1 * spread, (case, model, moved, spread)
            compared += 1
    assert compared >= 13  # of the 15 (3 refinements x 5 formulations): one may stop short


def _variations():
    groups = {}
    for r in RESULT["refinement"]:
        groups.setdefault((r["case"], r["level"], r["penalty"]), []).append(r)
    return list(groups.values())


def test_incompressibility_is_held():
    """The root-mean-square of J - 1 (tr eps in the linear models) over the layer, relative to the mean strain, in
    the run's sweep: below 0.02 up to 10 % strain in every formulation (Taylor-Hood P2-P1 holds it weakly); at 30 %
    the finite-strain runs reach 0.3 (the chapter says so), the linear ones stay below 0.01."""
    for r in ROWS:
        if r["strain"] <= 0.1 or r["model"] in ("linear-normal", "linear", "linear-exact-gap"):
            assert r["incompressibility"] < 0.02, r


def test_equal_force_interpolates_a_power_law():
    """equal_force against an exact power law F = delta^3 (interpolation in log F is then exact up to the
    spline's error, far below 1e-9 here)."""
    d = np.array([0.7, 0.85, 1.0, 1.2, 1.4])
    run = {"case": "P", "model": "x", "force": list(d**3), "approach": list(d), "contact_radius": list(d**0.5),
           "peak_pressure": list(d**2)}
    out = fs.equal_force(run, 1.1**3)
    assert out["approach"] == pytest.approx(1.1, rel=1e-9)
    assert out["contact_radius"] == pytest.approx(1.1**0.5, rel=1e-9)
    with pytest.raises(ValueError, match="outside the run's range"):
        fs.equal_force(run, 10.0)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="strain"):
        fs.thickness(0.1, 1.5)
    with pytest.raises(ValueError, match="variant"):
        fs.predicted_change("S", "sideways", 0.1, 0.1)


@pytest.mark.skipif(bool(fs.available()), reason=fs.available() or "NGSolve is installed")
def test_two_deformable_layers_are_refused():
    from cartilage.studies.finite_strain.solver import Body, Setup, solve

    with pytest.raises(NotImplementedError, match="setup.upper must be rigid"):
        solve(Setup(Body(1.0, 0.01), Body(2.0, 0.01), (1e-3,)), "linear")


@pytest.mark.skipif(bool(fs.available()), reason=fs.available() or "NGSolve is installed")
def test_a_coarse_case_recomputes_the_store():
    """Case P, h/a = 0.2, strain 0.03, L0 and N, recomputed (about 20 s): the forces agree with the store to
    1e-6 (Newton's tolerance is 1e-10 in energy norm; another machine's round-off is far below)."""
    rows, _ = fs.rows_for("P", 0.2, 0.03, models=("linear-normal", "neo-hookean"))
    for row in rows:
        stored = INDEX[("P", 0.2, 0.03, row["model"])]
        assert row["force"] == pytest.approx(stored["force"], rel=1e-6)
        assert row["approach_equal_force"] == pytest.approx(stored["approach_equal_force"], rel=1e-6)
