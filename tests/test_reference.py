"""The numerical reference solution of the unilateral problem, verified against the exact zero order."""

import warnings

import numpy as np
import pytest

from cartilage import ContactModel, RampLoad, StepLoad, reference, volterra, zero_order
from cartilage.reference import Grid

M0 = ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0)


def order(errors, ratio=2.0):
    errors = np.abs(errors)
    return np.log(errors[:-1] / errors[1:]) / np.log(ratio)


def test_elastic_instant_converges_at_second_order_to_the_closed_form():
    """t = 0 of a step load (an elastic layer): delta, peak, semi-axes and area against zero order."""
    z = zero_order.solve(M0, StepLoad(1.0), [0.0])
    rows = []
    for nodes in [10, 20, 40, 80]:
        r = reference.solve(M0, StepLoad(1.0), [0.0], nodes=nodes)
        a1, a2 = r.semi_axes()[0]
        rows.append([r.delta[0] / z.delta[0] - 1, r.peak[0] / z.eta[0] - 1, a1 / z.b[0] - 1,
                     r.area[0] / z.area[0] - 1])
        np.testing.assert_allclose(r.force, 1.0, rtol=1e-12)  # the load is imposed exactly
    rows = np.array(rows)
    assert np.all(order(rows[:, 0]) > 1.8)  # delta: measured 2.4, 1.9, 2.0
    assert np.all(order(rows[:, 1]) > 1.4)  # peak pressure: 1.4, 2.2, 1.9
    assert np.all(order(rows[:, 2]) > 1.9)  # x1 semi-axis (sub-grid boundary): 2.2, 2.1, 2.1
    assert abs(rows[-1, 0]) < 4e-5 and abs(rows[-1, 2]) < 5e-4 and abs(rows[-1, 3]) < 1e-3
    # Richardson extrapolation of delta from the two finest grids is an error estimate, sharper than either
    extrapolated = (4 * rows[-1, 0] - rows[-2, 0]) / 3
    assert abs(extrapolated) < 0.1 * abs(rows[-1, 0])


@pytest.mark.parametrize("load", [StepLoad(1.0), RampLoad(0.5, t_hold=2.0)], ids=repr)
def test_history_at_eps_zero_reproduces_the_zero_order_solution(load):
    t = np.linspace(0, 4, 41)
    r = reference.solve(M0, load, t, nodes=40)
    z = zero_order.solve(M0, load, t)
    on = z.delta > 0
    # tolerances are the measured errors at this resolution (40 nodes per semi-axis, 40 steps) rounded up
    np.testing.assert_allclose(r.delta[on], z.delta[on], rtol=6e-4)  # measured 2.4e-4 (step), 4.8e-4 (ramp)
    # a ramp from zero grows like t^(1/6) and its pressure like t^(2/3): the trapezoidal rule in time loses
    # accuracy over the first steps (error 5.8e-4 at t = 0.2), so the peak is compared from t = 0.5 on
    big = t >= 0.5
    np.testing.assert_allclose(r.peak[big], z.pressure(0.0, 0.0)[big], atol=5e-4 * z.eta.max())  # measured 2.2e-4
    np.testing.assert_allclose(r.aspect[on], 1 / z.beta[on], rtol=2e-3)
    # the sub-grid boundary estimate degrades near a rim that moved during the step: measured 2.1 %
    np.testing.assert_allclose(r.semi_axes()[on, 0], z.b[on], rtol=3e-2)
    np.testing.assert_allclose(r.semi_axes()[on, 1], (z.b / z.beta)[on], rtol=3e-2)
    x1, x2, P = r.full_plane(40)
    X1, X2 = np.meshgrid(x1, x2, indexing="ij")
    exact = z.pressure(X1, X2, t=[4.0])[0]
    assert np.max(np.abs(P - exact)) < 6e-4 * z.eta.max()  # measured 3.4e-4


def test_delta_has_no_time_discretisation_error_at_eps_zero():
    """At eps = 0, K F is integrated exactly by the trapezoidal rule (F piecewise linear), so delta(t_n)
    is the elastic delta for the force K F(t_n) on every time grid: a property of the scheme, checked here."""
    load = RampLoad(0.5, t_hold=2.0)
    coarse = reference.solve(M0, load, np.linspace(0, 4, 11), nodes=24)
    fine = reference.solve(M0, load, np.linspace(0, 4, 41), nodes=24)
    np.testing.assert_allclose(coarse.delta, fine.delta[::4], rtol=1e-12)


def test_second_order_in_the_time_step_for_the_pressure():
    """Peak pressure under a step load, fixed grid: differences between successive halvings of dt fall by 4."""
    peaks = [reference.solve(M0, StepLoad(1.0), np.linspace(0, 4, n), nodes=24).peak[-1] for n in [11, 21, 41, 81]]
    diffs = np.diff(peaks)
    assert np.all(order(diffs) > 1.8)  # measured 2.0, 2.0


def test_identity_delta01_holds_on_the_numerical_solution_at_eps_nonzero():
    """delta = A_10/A_00 + 2 (1 + e2^2) eps F / A_00 (delta01), nothing of the ellipse assumed.

    The moments are taken over the zone bounded by the sub-grid free boundary (ReferenceSolution.moment).
    """
    m = ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0, eps=0.1)
    t = np.linspace(0, 2, 11)
    residual = []
    for nodes in [20, 40, 80]:
        r = reference.solve(m, StepLoad(1.0), t, nodes=nodes)
        k = t.size - 1
        A00, A10 = r.moment(0, 0, k), r.moment(1, 0, k)
        residual.append(r.delta[k] / (A10 / A00 + 2 * (1 + m.e2**2) * m.eps * 1.0 / A00) - 1)
    assert np.all(order(residual) > 1.8)  # measured 2.0, 2.3
    assert abs(residual[-1]) < 5e-3


def test_identity_rel1_holds_and_Psi_j_as_printed_does_not():
    """2 (1 + e2^2) K F = mu (A_11 - delta A_01) + (mu eps / 2) M^(2) P (rel1) holds on the numerical solution.

    M^(2) P = iint Psi_2^2 Delta P = iint P Delta(Psi_2^2) over the plane (Green, Bound1, Bound2), which the
    trapezoidal rule integrates at second order. Psi_j as printed (for j = 1) puts K in front of M^(2) P; that
    version of the identity does not converge to zero (erratum Psi_j).
    """
    m = ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0, eps=0.1)
    t = np.linspace(0, 2, 11)
    residual, printed = [], []
    for nodes in [20, 40, 80]:
        r = reference.solve(m, StepLoad(1.0), t, nodes=nodes)
        k = t.size - 1
        X1, X2 = r.grid.mesh()
        lap_psi2_sq = 8 * X1**2 + 8 * m.e2**4 * X2**2 + 4 * (1 + m.e2**2) * m.Psi2(X1, X2)
        M2 = r.integrate(r.P * lap_psi2_sq)  # at every time
        base = m.mu * (r.moment(1, 1, k) - r.delta[k] * r.moment(0, 1, k))
        lhs = 2 * (1 + m.e2**2) * StepLoad(1.0).K(t[k], m.chi)
        residual.append((base + 0.5 * m.mu * m.eps * M2[k]) / lhs - 1)
        printed.append((base + 0.5 * m.mu * m.eps * volterra.K(M2, t, m.chi)[k]) / lhs - 1)
    assert np.all(order(residual) > 1.8)  # measured 2.2, 2.3
    assert abs(residual[-1]) < 3e-2
    extrapolated = printed[-1] - (printed[-2] - printed[-1]) / 3  # Richardson, second order
    assert extrapolated > 0.1  # measured 0.16: the printed form is off by (mu eps / 2) chi int M^(2)


def test_robustness_domain_convergence_coarse_grid_and_input():
    t = np.linspace(0, 2, 5)
    small = Grid(8, 10, 0.1, 0.1)
    with pytest.raises(reference.DomainError, match=r"reaches the edge of the rectangle at t = 0"):
        reference.solve(M0, StepLoad(1.0), t, grid=small, grow=False)
    grown = reference.solve(M0, StepLoad(1.0), t, grid=Grid(12, 18, 0.1, 0.1))  # enlarged until the zone fits
    assert grown.grid.n1 > 12
    with pytest.raises(reference.ConvergenceError, match=r"active-set changes per iteration: \[\d+\]"):
        reference.solve(M0, StepLoad(1.0), t, nodes=20, max_iter=1)
    with pytest.warns(reference.CoarseGridWarning, match=r"spans only \d+ grid nodes"):
        reference.solve(M0, StepLoad(1.0), t, nodes=5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        reference.solve(M0, StepLoad(1.0), t, nodes=20)
    with pytest.raises(ValueError, match=r"nodes = 2 is outside its valid range"):
        reference.solve(M0, StepLoad(1.0), t, nodes=2)
    with pytest.raises(ValueError, match=r"starting at t = 0"):
        reference.solve(M0, StepLoad(1.0), [1.0, 2.0])
    with pytest.raises(TypeError, match=r"ContactModel"):
        reference.solve(None, StepLoad(1.0), t)
