"""The first-order solution (Section 4.2, Section 5): limits, solver agreement, orders, closure, validity."""

import warnings

import numpy as np
import pytest

from cartilage import ContactModel, RampLoad, StepLoad, TabulatedLoad, cases, first_order, reference, zero_order

LOADS = [StepLoad(1.0), RampLoad(0.5, t_hold=2.0), TabulatedLoad([0, 1, 2, 3, 5], [0.2, 0.4, 0.5, 1.2, 1.3])]
T = np.linspace(0, 4, 401)


def model(eps, e1=0.6, e2=0.8):
    return ContactModel(e1=e1, e2=e2, mu=2.0, chi=1.0, eps=eps)


def slope(x, y):
    return np.polyfit(np.log(x), np.log(np.abs(y)), 1)[0]


@pytest.mark.parametrize("load", LOADS, ids=repr)
def test_eps_zero_is_the_zero_order_solution_remark_2(load):
    sol = first_order.solve(model(0.0), load, T)
    ref = zero_order.solve(model(0.0), load, T)
    # measured within 7.5e-16 relative: at eps = 0 the first-order equations are the zero-order ones
    for name in ["b", "beta", "eta", "delta"]:
        np.testing.assert_allclose(getattr(sol, name), getattr(ref, name), rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(sol.area, ref.area, rtol=1e-13)


@pytest.mark.parametrize("load", LOADS, ids=repr)
@pytest.mark.parametrize("eps", [0.03, -0.03])
def test_marching_and_section_5_iteration_agree(load, eps):
    """The two solvers of the same discrete equations (they share the equations' code, _update and _shape, so
    this checks the solvers; test_first_order_independent.py checks the equations). Tolerance 1e-10 each:
    measured 2.3e-10 apart; bound 1e-8."""
    a = first_order.solve(model(eps), load, T, method="marching")
    b = first_order.solve(model(eps), load, T, method="iteration")
    contact = b.B > 0
    for name in ["eta_hat", "beta", "B"]:
        x, y = getattr(a, name)[contact], getattr(b, name)[contact]
        assert np.max(np.abs(x / y - 1)) < 1e-8, name
    assert np.max(np.abs(a.A - b.A)) < 1e-8 * np.max(np.abs(b.A))
    assert np.max(np.abs(a.delta - b.delta)) < 1e-8 * np.max(b.delta)


def test_residual_of_EqFP_new_is_order_eps_squared_where_the_theta_terms_are_exact():
    """At a point of the initial zone (in contact since t = 0) the residual is O(eps^2).

    Solving the printed system (eps theta terms of the wrong sign) would leave an O(eps) residual here.
    A point that entered later sees the theta approximation: O(eps) (see the chapter).
    """
    eps = np.array([0.005, 0.01, 0.02, 0.04])
    inner, outer = [], []
    for e in eps:
        sol = first_order.solve(model(e), StepLoad(1.0), T)
        k = T.size - 1
        inner.append(first_order.eqfp_residual(sol, 0.3 * sol.b[k], 0.2 * sol.b[k] / sol.beta[k], k))
        outer.append(first_order.eqfp_residual(sol, 0.93 * sol.b[k], 0.0, k))
    assert slope(eps, inner) == pytest.approx(2.0, abs=0.1)  # measured 1.994
    assert slope(eps, outer) == pytest.approx(1.0, abs=0.1)  # measured 1.034
    assert abs(inner[0]) < 2e-6  # measured 1.3e-7: a truncation error (eps^2), not rounding


def test_the_paper_extra_relations_are_consequences_up_to_the_order_of_the_approximation():
    """varepsilon_1 and rel2aaa on the solution: O(eps^2) before memory builds up, O(eps) later (theta terms)."""
    eps = np.array([0.005, 0.01, 0.02, 0.04])
    early, late = [], []
    for e in eps:
        c = first_order.consistency(first_order.solve(model(e), StepLoad(1.0), T))
        early.append([c["varepsilon_1"][1], c["rel2aaa"][1]])
        late.append([c["varepsilon_1"][-1], c["rel2aaa"][-1]])
    early, late = np.abs(early), np.abs(late)
    assert slope(eps, early[:, 0]) == pytest.approx(2.0, abs=0.1)  # measured 1.993
    assert slope(eps, early[:, 1]) == pytest.approx(2.0, abs=0.15)  # measured 2.003
    assert 0.8 < slope(eps, late[:, 0]) < 1.3  # measured 1.02
    assert 0.8 < slope(eps, late[:, 1]) < 1.3  # measured 1.09


def test_the_library_force_check_returns_the_load():
    """FirstOrderSolution.force (Gauss in the elliptic radius, midpoint in the angle) against F itself; the
    independent quadrature is in test_first_order_independent.py. Measured 2.7e-9 under a step load."""
    step = first_order.solve(model(0.05), StepLoad(1.0), np.linspace(0, 4, 101))
    np.testing.assert_allclose(step.force(t=[0.0, 2.0, 4.0], n_r=64, n_psi=128), 1.0, rtol=5e-8)


def test_pressure_at_eps_zero_matches_the_exact_zero_order_pressure():
    t = np.linspace(0, 4, 801)
    sol = first_order.solve(model(0.0), StepLoad(1.0), t)
    ref = zero_order.solve(model(0.0), StepLoad(1.0), t)
    x1 = np.linspace(-1.0, 1.0, 9) * ref.b[-1]
    P = sol.pressure(x1, 0.3, t=[1.0, 4.0])
    # K_inv on the 800-step grid against the exact memory: measured 1.6e-7 eta0
    np.testing.assert_allclose(P, ref.pressure(x1, 0.3, t=[1.0, 4.0]), atol=2e-6 * ref.eta[0])


def test_boundary_is_the_zero_set_of_Q0_plus_eps_Q1():
    sol = first_order.solve(model(0.05), StepLoad(1.0), T[:50])
    x1, x2 = sol.boundary(64)
    k = 30
    B, be, A, eps = sol.B[k], sol.beta[k], sol.A[:, k], 0.05
    u1, u2 = x1[k] ** 2 / B, x2[k] ** 2 / B
    q = 1 - u1 - be**2 * u2 + eps * (A[0] * u1 * u1 + A[1] * u1 * u2 + A[2] * u2 * u2)
    np.testing.assert_allclose(q, 0.0, atol=1e-13)  # measured 5.6e-16
    # a's in the paper's variables: Q1 = a40 x1^4 + ...
    np.testing.assert_allclose(sol.a40[k] * B**2, A[0], rtol=1e-14)  # one division and one product


def test_validity_limits():
    """Above an estimated error of 2 % in the approach the library warns (its own AccuracyWarning, nothing else is
    checked; eps = 0.35: 2.2 %); well inside it does not (eps = 0.05: 0.17 %). The errors beyond the limits are
    in test_bad_input.py."""
    doubtful = r"first order: its approach may be off by about 2 % .* misses the identity delta01"
    with pytest.warns(first_order.AccuracyWarning, match=doubtful):
        first_order.solve(model(0.35), StepLoad(1.0), T)
    with warnings.catch_warnings():
        warnings.simplefilter("error", first_order.AccuracyWarning)
        first_order.solve(model(0.05), StepLoad(1.0), T)


@pytest.mark.parametrize("e1, e2, eps, low, high", [
    (0.421, 0.8407, -0.608, 0.9, 1.6),  # the OA knee's shape and eps_hat, standing: measured 1.33
    (1.0, 1.0, 0.464, 0.9, 1.6),  # the hip's, standing: measured 1.10
    (0.6, 0.8, -0.3, 0.9, 1.6),  # the default shape: measured 1.21
])
def test_the_error_estimate_against_the_reference(e1, e2, eps, low, high):
    """error_estimate (the identity delta01 missed) against the first order's actual error in the approach, measured
    by the numerical reference of the full problem (48 nodes; against 96 nodes its approach moves by at most 2e-4,
    below 1 % of the errors measured). The OA knee case has a perturbation of 0.28 with a negative correction on the
    boundary: the zone stays bounded and the first order is accurate to 3 %, where the library used to refuse it (gamma
    < 0 never opens the zone). The ratios, measured in twelve cases from 1.0 to 1.4, are bounded here by
    [0.9, 1.6]: the estimate neither hides the error nor exaggerates it twofold."""
    m = ContactModel(e1, e2, 1.0, 1.0, eps)
    t = np.array([0.0, 1.0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", first_order.AccuracyWarning)
        sol = first_order.solve(m, StepLoad(1.0), t)
    ref = reference.solve(m, StepLoad(1.0), t, nodes=48)
    actual = np.max(np.abs(sol.delta / ref.delta - 1))
    ratio = sol.error_estimate.max() / actual
    assert low < ratio < high, ratio


def test_the_section_5_iteration_diverges_where_marching_converges():
    with pytest.raises(first_order.ConvergenceError, match=r"Section 5 iteration did not converge") as info:
        first_order.solve(model(-0.3), StepLoad(1.0), T, method="iteration")
    assert len(info.value.history) > 3
    with pytest.warns(first_order.AccuracyWarning):  # eps = -0.3: an estimated error of 2.1 %
        assert first_order.solve(model(-0.3), StepLoad(1.0), T).t.size == T.size


def test_elastic_limit_chi_zero_holds_the_solution_under_a_held_load():
    """chi = 0: no memory, K F = F, so under a held load the first-order solution does not change."""
    m = cases.default(chi=0.0, eps=0.05)
    sol = first_order.solve(m, StepLoad(1.0), np.linspace(0, 2, 21))
    for name in ["b", "beta", "eta", "delta", "a40", "a22", "a04"]:
        values = getattr(sol, name)
        # the solver's tolerance is 1e-10: measured 5.4e-12
        np.testing.assert_allclose(values, values[0], rtol=1e-9, atol=1e-12)
    held = first_order.solve(m, TabulatedLoad([0, 1, 2], [0.0, 1.0, 1.0]), np.linspace(0, 2, 21))
    np.testing.assert_allclose(held.delta[10:], sol.delta[0], rtol=1e-9)  # measured 3.6e-11


@pytest.mark.parametrize("load", [StepLoad(1.0), RampLoad(0.5, t_hold=2.0)], ids=["step", "ramp"])
def test_a_graded_time_grid_gives_the_fine_grid_solution(load):
    """The grids users get (``physical.solve`` merges a uniform grid with the requested times and the load's
    breakpoints) are graded and irregular: 105 times, geometric near 0 and 40 seeded random ones. On them the march
    uses a different weight at every step, where a uniform grid uses one; the approach and semi-axis at 0.5, 1, 2, 5
    and 10 agree with a uniform grid of 4001 steps (its error 1e-8, second order) to 3.2e-6 (step) and 1.5e-5 (ramp),
    measured; bound 2e-4. An off-by-one in the march's weights (w0[n - 2] for w0[n - 1]) fails here: it changes the
    approach by 1e-3 on such grids or makes the march break down, and cannot be seen on a uniform grid."""
    rng = np.random.default_rng(25)
    common = np.array([0.5, 1.0, 2.0, 5.0, 10.0])
    graded = np.unique(np.concatenate((10.0 * np.expm1(np.linspace(0, 3, 61)) / np.expm1(3), rng.uniform(0, 10, 40),
                                       common)))
    fine = np.unique(np.concatenate((np.linspace(0, 10, 4001), common)))
    a = first_order.solve(cases.FIRST_ORDER, load, graded)
    b = first_order.solve(cases.FIRST_ORDER, load, fine)
    ia, ib = np.searchsorted(graded, common), np.searchsorted(fine, common)
    assert np.max(np.abs(a.delta[ia] / b.delta[ib] - 1)) < 2e-4
    assert np.max(np.abs(a.b[ia] / b.b[ib] - 1)) < 2e-4
