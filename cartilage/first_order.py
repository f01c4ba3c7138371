"""The first-order approximation (Section 4.2) and the algorithm of Section 5.

The system
----------
The ansatz ``contact1``, ``omega_1`` is ``P = K^{-1}(eta (Q0 + eps Q1)^2)`` on the zone
``{Q0 + eps Q1 >= 0}``, with ``Q0 = 1 - x1^2/b^2 - beta^2 x2^2/b^2`` and
``Q1 = a40 x1^4 + a22 x1^2 x2^2 + a04 x2^4``. It satisfies ``Bound1`` and ``Bound2`` exactly.
Substituting it into ``EqFP_new2`` and collecting powers of x gives six equations, which
:func:`cartilage.symbolic.first_order_system` derives. They differ from the printed
``varepsilon_1_20`` .. ``varepsilon_1_04`` in the sign of every ``eps theta`` term (see the errata);
this module solves the derived system.

The closure
-----------
Six equations, seven unknowns (eta, delta, b, beta, a40, a22, a04). The load enters through
equilibrium ``load``: the zone grows, so K commutes with the integral over it and

    K F(t) = iint_{omega_1(t)} eta (Q0 + eps Q1)^2 dx                           (closure)

which is exact for the ansatz. It is the seventh equation. The paper's ``varepsilon_1`` cannot
play that role: at eps = 0 it is satisfied identically by every ellipse with beta = beta0, so it
leaves b undetermined. ``rel2aaa`` can (at eps = 0 it is K applied to ``a_0(0)``), and both are
then consequences of the system up to the order of the approximation: :func:`consistency`
measures their residuals.

The theta approximation
-----------------------
``theta_{2k,2l} = K^{-1}(eta b^{-2k} beta^{2l})`` (``theta``) lets K^{-1} act on the polynomial
coefficients of ``grad Psi_2 . grad p0`` (``nabla_0``). That treats every point as in contact since
t = 0; a point that enters the zone later has p = 0 before its critical time (compare
``P_0_fin2``), so at such points the first-order equation holds only up to an O(eps) error.
:meth:`FirstOrderSolution.pressure` applies K^{-1} with the critical times, as ``P_0_fin2`` does.

Time discretisation
-------------------
The memory terms are K^{-1} on the time grid (product integration of the linear interpolant,
:mod:`cartilage.volterra`): second order in the step where the functions under K^{-1} are smooth, which needs
the load's breakpoints among the grid times (first order otherwise). A load that starts from zero makes the
zone grow like (t - onset)^(1/6), so those functions grow like (t - onset)^(1/3) and the order is 4/3
(``tests/test_first_order_independent.py`` measures 2.00 and 1.35 .. 1.40).

Unknowns are solved in variables scaled with b (``eta = eta_hat b^4``, ``a_ij = A_ij / b^4``,
``B = b^2``; :func:`cartilage.symbolic.first_order_scaled`), which stay regular when the zone is a
point (a ramp at t = 0).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import sympy as sp

from . import inputs, moments, problem, symbolic, volterra, zero_order, zone
from .errors import ConvergenceError
from .loads import PiecewiseLinearLoad
from .model import ContactModel
from .zone import ValidityError

__all__ = ["FirstOrderSolution", "ConvergenceError", "ValidityError", "AccuracyWarning", "solve", "consistency",
           "eqfp_residual", "ACCURACY_WARN"]

#: the estimated relative error of the first-order approach (:attr:`FirstOrderSolution.error_estimate`) above
#: which :func:`solve` warns and the book calls the first order doubtful: 2 %, reached in the default case
#: (e1 = 0.6, e2 = 0.8, mu = 2) at eps = 0.33, where the approach changes by 20 %
ACCURACY_WARN = 0.02


class AccuracyWarning(UserWarning):
    """The first-order approach is estimated to be off by more than :data:`ACCURACY_WARN` (the identity
    ``delta01``, exact for the full problem, is missed by that much)."""


@lru_cache(maxsize=1)
def _compiled():
    """Numeric functions of the derived scaled system (sympy -> numpy, once)."""
    r = symbolic.first_order_scaled()
    s = r["symbols"]
    th = [s[f"theta{k}"] for k in ("20", "22", "40", "42", "44")]
    A = [s["A40"], s["A22"], s["A04"]]
    shape_args = [s["eta_hat"], s["beta"], s["B"], *th, s["mu"], s["e2"]]
    shape = sp.lambdify(shape_args, [r["A40"], r["A22"], r["A04"]], "numpy", cse=True)
    beta_sq = sp.lambdify([*th, *A, s["mu"], s["e1"], s["e2"], s["eps"]], r["beta_squared"], "numpy", cse=True)
    eta_hat = sp.lambdify([*th, *A, s["beta"], s["mu"], s["eps"]], r["eta_hat"], "numpy", cse=True)
    return shape, beta_sq, eta_hat


def _g(y):
    """The functions under K^{-1} in ``theta``: eta b^{-2k} beta^{2l} = eta_hat B^{2-k} beta^{2l}."""
    eta_hat, beta, B = y
    b2 = beta * beta
    eb2 = eta_hat * b2
    return np.array([eta_hat * B, eb2 * B, eta_hat, eb2, eb2 * b2])


def _shape(y, theta, model):
    """A40, A22, A04 from the quartic equations (``varepsilon_1_40``, ``_22``, ``_04``), given (eta_hat, beta, B)."""
    return np.array(_compiled()[0](*y, *theta, model.mu, model.e2))


def _all_positive(x) -> bool:
    """Every entry > 0 (a NaN fails); cheap for the scalars of a marching step."""
    return bool(x.min() > 0) if x.ndim else bool(x > 0)


def _points(x1, x2):
    """Finite coordinate arrays broadcast together."""
    x1, x2 = inputs.real_array("x1", x1), inputs.real_array("x2", x2)
    try:
        return np.broadcast_arrays(x1, x2)
    except ValueError:
        raise ValueError(f"x1 and x2 must broadcast to one shape, got {x1.shape} and {x2.shape}") from None


def _update(y, theta, KF, model, when=None):
    """One sweep of the Section 5 algorithm at fixed memory terms: (eta_hat, beta, B) -> new values.

    The A's come from the quartic equations with the given (eta_hat, beta, B); then beta, eta_hat
    from the x1^2, x2^2 equations and B from the closure.
    """
    _, beta_sq, eta_hat_of = _compiled()
    A = _shape(y, theta, model)
    with np.errstate(invalid="ignore"):
        beta_new = np.sqrt(beta_sq(*theta, *A, model.mu, model.e1, model.e2, model.eps))
    eta_new = eta_hat_of(*theta, *A, beta_new, model.mu, model.eps)
    if not (_all_positive(beta_new) and _all_positive(eta_new)):
        raise ValidityError(f"the first-order equations have no admissible solution{zone.at(when)}: the x1^2 and x2^2 "
                            f"equations give no positive beta^2 and eta (the eps terms dominate)",
                            f"reduce |eps| (eps = {model.eps:g})")
    I = zone.integral_p(beta_new, model.eps * A, when=when)
    B_new = np.cbrt(KF / (eta_new * I))
    return np.array([eta_new, beta_new, B_new]), A


@dataclass(frozen=True)
class FirstOrderSolution:
    """First-order solution on a time grid; arrays indexed like ``t``.

    ``eta`` (eta^(1)), ``delta`` (delta^(1)), ``b`` (b_1), ``beta`` (beta_1), ``a40, a22, a04``
    (``Q1``); ``theta`` the memory terms theta_{2k,2l} as a dict keyed "20", "22", "40", "42", "44";
    ``perturbation`` the size of eps Q1 relative to Q0 at the boundary (:func:`cartilage.zone.perturbation`: how far
    the zone departs from the ellipse, not a validity limit); ``error_estimate`` the estimated relative error of
    the approach;
    ``iterations``: Newton iterations per step (marching) or sweeps over the history (iteration).
    At an instant with no contact (b = 0, a ramp at t = 0) the zone is a point and a_ij are 0.
    """

    model: ContactModel
    load: PiecewiseLinearLoad
    t: np.ndarray
    method: str
    eta_hat: np.ndarray = field(repr=False)
    beta: np.ndarray = field(repr=False)
    B: np.ndarray = field(repr=False)
    A: np.ndarray = field(repr=False)
    theta: dict = field(repr=False)
    iterations: np.ndarray = field(repr=False)

    @property
    def b(self):
        return np.sqrt(self.B)

    @property
    def eta(self):
        return self.eta_hat * self.B**2

    @property
    def delta(self):
        """``varepsilon_1_00``: ``mu delta = 4 eta (1 + beta^2) / b^2``."""
        return 4.0 * self.eta_hat * self.B * (1.0 + self.beta**2) / self.model.mu

    def _a(self, i):
        return np.divide(self.A[i], self.B**2, out=np.zeros_like(self.B), where=self.B > 0)

    @property
    def a40(self):
        return self._a(0)

    @property
    def a22(self):
        return self._a(1)

    @property
    def a04(self):
        return self._a(2)

    @property
    def perturbation(self):
        return zone.perturbation(self.beta, self.model.eps * self.A)

    @property
    def error_estimate(self):
        """The estimated relative error of the first-order approach at every t: by how much the solution misses
        the identity ``delta01`` (``varepsilon_1`` of :func:`consistency`), which the full problem satisfies
        exactly and the first-order system does not impose (it closes with equilibrium).

        Measured against the numerical reference of the full problem: 1.0 to 1.4 times the first order's actual
        error in the approach in twelve cases with |eps mu^(2/3)| from 0.28 to 0.7 (``tests/test_first_order.py``
        asserts three), 0.7 to 3.2 times for the eight joint presets in the three readings of the tangential term
        (``tests/test_preset_data.py``; 0.7, an underestimate, at |eps_hat| = 0.82), and up to 3
        times for small eps, where the actual error falls like eps^2 and the estimate like eps.
        """
        return np.abs(consistency(self)["varepsilon_1"])

    @property
    def area(self):
        """Area of the zone ``{Q0 + eps Q1 >= 0}``: ``A_00`` over it."""
        return zone.moment(0, 0, self.B, self.beta, self.model.eps * self.A, self.model.e1, self.model.e2)

    def moment(self, k, l):
        """``A_{k,l}`` (``IntPhi_kl``) over the first-order zone at every t."""
        k = inputs.integer("k", k, 0, moments.MAX_ORDER)
        l = inputs.integer("l", l, 0, moments.MAX_ORDER - k)
        return zone.moment(k, l, self.B, self.beta, self.model.eps * self.A, self.model.e1, self.model.e2)

    @property
    def peak(self):
        """P^(1)(0, t), the pressure at the centre."""
        return self.pressure(0.0, 0.0)

    def semi_axes(self):
        """The zone's extent along x1 and x2 at every t, shape ``(len(t), 2)``: where {Q0 + eps Q1 >= 0} meets the
        axes."""
        u = zone.radius2(self.beta, self.model.eps * self.A, np.array([0.0, np.pi / 2]))
        return np.sqrt(self.B[:, None] * u) / np.stack([np.ones_like(self.beta), self.beta], axis=1)

    def pressure_integral(self, f, nodes: int = 24):
        """``iint f P dx`` over the zone at every t, for a weight f(x1, x2) even in x1 and in x2.

        The zone grows, so K^{-1} commutes with the integral over it: the result is K^{-1} of ``iint f p dx``
        with p = eta (Q0 + eps Q1)^2 the ansatz (the theta approximation's reading of P, as in ``omega_1``). In
        the zone's elliptic polar coordinates (:mod:`cartilage.zone`) the radial integral is Gauss-Legendre with
        ``nodes`` points up to the boundary on each ray, the angular one the midpoint rule on the rays of
        :data:`cartilage.zone.PSI` (the first quadrant, four times: f is even).
        """
        nodes = inputs.integer("nodes", nodes, 1, 1000)
        u, w = np.polynomial.legendre.leggauss(nodes)
        c, s = np.cos(zone.PSI), np.sin(zone.PSI)
        U = zone.radius2(self.beta, self.model.eps * self.A)  # (times, rays): squared elliptic radius of the boundary
        r = np.sqrt(U)[..., None] * 0.5 * (u + 1)  # (times, rays, nodes)
        b = np.sqrt(self.B)[:, None, None]
        x1, x2 = b * r * c[None, :, None], b * r * s[None, :, None] / self.beta[:, None, None]
        g = zone.gamma(self.beta, self.model.eps * self.A)[..., None]
        q = 1 - r * r + g * r**4
        weight = np.broadcast_to(np.asarray(f(x1, x2), dtype=float), q.shape)
        radial = np.sum(weight * q * q * r * w * 0.5 * np.sqrt(U)[..., None], axis=-1)  # dx = B r / beta dr dpsi
        p_moment = self.eta * self.B / self.beta * np.sum(radial, axis=-1) * 4 * (0.5 * np.pi / zone.N_PSI)
        return volterra.K_inv(p_moment, self.t, self.model.chi)

    def boundary(self, n: int = 200):
        """The contour ``Q0 + eps Q1 = 0`` at every t: arrays ``x1, x2`` of shape ``(len(t), n)``, n >= 3 points."""
        n = inputs.integer("n", n, 3, 10**6)
        # measured: 4.0 doubles a point and time (tests/test_memory.py)
        inputs.memory(8.0 * 5 * n * self.t.size, "the first-order boundary at these times")
        psi = np.linspace(0.0, 2.0 * np.pi, n)
        r = np.sqrt(self.B[:, None] * zone.radius2(self.beta, self.model.eps * self.A, psi))
        return r * np.cos(psi), r * np.sin(psi) / self.beta[:, None]

    def polynomial(self, x1, x2):
        """``Q0 + eps Q1`` at every t (rows) at the points (x1, x2) of the bounded zone, and -1 outside it."""
        x1, x2 = (np.ravel(v) for v in _points(x1, x2))
        # measured: 11 doubles a point and time, here and in pressure (tests/test_memory.py)
        inputs.memory(8.0 * 14 * x1.size * self.t.size, "the first-order zone polynomial at these points and times")
        B, beta = self.B[:, None], self.beta
        safe_B = np.where(B > 0, B, 1.0)
        r2, psi = zone.elliptic_polar(x1[None, :], x2[None, :], safe_B, beta[:, None])
        g = zone.gamma(self.beta, self.model.eps * self.A, psi)  # per time, at each point's own angle
        q = 1.0 - r2 + g * r2 * r2
        inside = (B > 0) & (r2 < zone.radius2(self.beta, self.model.eps * self.A, psi))
        return np.where(inside, q, -1.0)

    def _indices(self, t):
        """Indices of the grid times t (to rounding); ValueError for a time off the grid."""
        t = np.atleast_1d(inputs.real_array("t", t))
        if t.ndim != 1 or t.size == 0:
            raise ValueError(f"t must be a non-empty 1-D array of grid times, got shape {t.shape}")
        right = np.minimum(np.searchsorted(self.t, t), self.t.size - 1)
        left = np.maximum(right - 1, 0)
        nearest = np.where(np.abs(self.t[left] - t) < np.abs(self.t[right] - t), left, right)
        if not np.allclose(self.t[nearest], t, rtol=0, atol=1e-12 * max(1.0, self.t[-1])):
            raise ValueError("t must be times of the solution's grid (K^{-1} is applied on it)")
        return nearest

    def pressure(self, x1, x2, t=None):
        """``P^(1) = K^{-1}(eta (Q0 + eps Q1)^2)`` (``omega_1``) with each point's critical time.

        p is zero at a point until the zone reaches it, as in ``P_0_fin2``. K^{-1} is applied on
        the solution's time grid (second order in the step); ``t``, if given, must be grid times.
        Shape ``(len(t),) + broadcast(x1, x2).shape``.
        """
        shape = _points(x1, x2)[0].shape
        keep = np.arange(self.t.size) if t is None else self._indices(t)
        q = self.polynomial(x1, x2)
        p = np.where(q > 0, (self.eta_hat * self.B**2)[:, None] * q * q, 0.0)
        return volterra.K_inv(p, self.t, self.model.chi)[keep].reshape((keep.size,) + shape)

    def force(self, t=None, n_r: int = 24, n_psi: int = 64):
        """``iint P dx`` over the zone by quadrature at the times ``t`` (default: all): a check of ``load``.

        Gauss-Legendre in the elliptic radius, midpoint rule in psi (``cartilage.zone``).
        """
        n_r = inputs.integer("n_r", n_r, 1, 1000)
        n_psi = inputs.integer("n_psi", n_psi, 4, 10**4)
        indices = np.arange(self.t.size) if t is None else self._indices(t)
        u, w = np.polynomial.legendre.leggauss(n_r)
        psi = (np.arange(n_psi) + 0.5) * 2 * np.pi / n_psi
        out = []
        for k in indices:
            beta = self.beta[k]
            R = np.sqrt(zone.radius2(beta, self.model.eps * self.A[:, k], psi))[:, None]
            r = 0.5 * R * (u[None, :] + 1)
            b = np.sqrt(self.B[k])
            P = self.pressure(b * r * np.cos(psi)[:, None], b * r * np.sin(psi)[:, None] / beta, t=[self.t[k]])[0]
            out.append(self.B[k] / beta * np.sum(P * r * 0.5 * R * w[None, :]) * 2 * np.pi / n_psi)
        return np.array(out)


def _zero_order_start(model, load, t):
    z = zero_order.solve(model, load, t)
    return np.stack([zero_order.eta0(np.ones_like(t), model), z.beta, z.b**2])


def _predict(y, KF, n, lagrange, smooth, y0):
    """Predictor for step n from the solved steps, in the variables (eta_hat, beta, B^3 / K F).

    B^3 / K F = 1 / (eta_hat I) stays nearly constant while B itself grows like (K F)^(1/3), singularly for a
    ramp from zero: extrapolating it keeps the predictor good from the first steps on. The parabola through
    the last three steps, in the variable (K F)^(1/3) (the weights ``lagrange``), is used where the load is
    smooth, the last step's values across a load kink, and the zero-order solution where there is no history
    with contact yet.
    """
    if n == 0 or KF[n] <= 0 or KF[n - 1] <= 0:
        return y0[:, n].copy()
    first = n - 3 if smooth[n] and KF[n - 3] > 0 else n - 1
    z = y[:, first:n].copy()
    z[2] = z[2] ** 3 / KF[first:n]
    z = z @ lagrange[n - 3][::-1] if first == n - 3 else z[:, 0]
    z[2] = np.cbrt(z[2] * KF[n])
    return z


def _march(model, KF, t, y0, tol, max_iter, kinks):
    """Causal time marching: one Newton solve per step for (eta_hat, beta, B), memory applied step by step.

    K^{-1} is applied with the recurrence of :func:`cartilage.volterra.K_inv_weights`: at step n the memory
    terms are ``slope * g(y_n) + offset``, with the past folded into ``offset``. Each step starts from
    :func:`_predict` and is solved by :func:`_newton`.
    """
    n_t = t.size
    y = np.empty((3, n_t))
    theta = np.empty((5, n_t))
    iterations = np.zeros(n_t, dtype=int)
    chi = model.chi
    decay, w0, w1 = volterra.K_inv_weights(t, chi) if chi > 0 else (None, None, None)
    scale = np.maximum(np.abs(y0), 1e-300)
    lagrange, smooth = _predictor_weights(KF, t, kinks)
    memory, g_prev, no_offset = np.zeros(5), np.zeros(5), np.zeros(5)
    newton = {"J_inv": None, "rho": 0.9}  # no observed contraction yet: be conservative

    for n in range(n_t):
        if n == 0 or chi == 0:
            slope, offset = 1.0, no_offset
        else:
            slope = 1.0 - chi * w1[n - 1]
            offset = -chi * (decay[n - 1] * memory + w0[n - 1] * g_prev)

        def residual(Y, n=n, slope=slope, offset=offset):
            return Y - _update(Y, slope * _g(Y) + offset, KF[n], model, t[n])[0]

        current, it = _newton(residual, _predict(y, KF, n, lagrange, smooth, y0), scale[:, n], offset, newton, tol,
                              max_iter, t[n])
        y[:, n], iterations[n] = current, it
        g = _g(current)
        theta[:, n] = slope * g + offset
        if chi > 0 and n > 0:
            memory = decay[n - 1] * memory + w0[n - 1] * g_prev + w1[n - 1] * g
        g_prev = g
    return y, _shape(y, theta, model), theta, iterations


def _predictor_weights(KF, t, kinks):
    """Lagrange weights of the parabola through steps n-1, n-2, n-3 for each step n >= 3, and whether no load kink
    lies between (``smooth``). The predictor extrapolates in s = (K F)^(1/3), proportional to b^2 at zero order:
    the solution is smooth in the size of the zone even where it is not in t (a ramp from zero grows like
    t^(1/3)); where K F has a plateau (chi = 0 under a held load) it extrapolates in t."""
    n_t = t.size
    s = np.cbrt(KF)
    if np.any(np.diff(s) <= 0):
        s = t
    h0, h1, h2 = (s[3:] - s[2:-1], s[3:] - s[1:-2], s[3:] - s[:-3]) if n_t > 3 else (np.ones(0),) * 3
    lagrange = np.stack([h1 * h2 / ((h1 - h0) * (h2 - h0)), -h0 * h2 / ((h1 - h0) * (h2 - h1)),
                         h0 * h1 / ((h2 - h0) * (h2 - h1))], axis=1)
    smooth = np.concatenate((np.zeros(3, bool), [not np.any((kinks > t[n - 3]) & (kinks < t[n])) for n in
                                                 range(3, n_t)]))
    return lagrange, smooth


def _newton(residual, current, sc, offset, state, tol, max_iter, when):
    """Newton with a chord Jacobian (finite differences, refreshed whenever convergence slows), carried in
    ``state`` from step to step with the observed contraction rho; stops when the estimated error
    ``rho / (1 - rho) |dy|`` is below ``tol``, so a step usually costs one or two evaluations of the system.
    Returns (solution, iterations)."""
    history = []
    for it in range(1, max_iter + 1):
        R = residual(current)
        if state["J_inv"] is None or (it > 2 and history[-1] > 0.1 * history[-2]):
            h = 1e-7 * np.maximum(np.abs(current), 1e-8 * sc)
            Rh = residual(current[:, None] + np.diag(h), offset=offset[:, None])
            state["J_inv"] = np.linalg.inv((Rh - R[:, None]) / h[None, :])
        step = state["J_inv"] @ R
        current = current - step
        history.append(float(np.max(np.abs(step) / sc)))
        if it > 1:
            state["rho"] = min(history[-1] / max(history[-2], 1e-300), 0.9)
        rho = state["rho"]
        # a single step is trusted only if it was already small (the carried rho may not apply)
        if (rho / (1.0 - rho) * history[-1] < tol and (it > 1 or history[-1] < 1e5 * tol)) \
                or history[-1] < 1e-3 * tol:
            return current, it
    raise ConvergenceError(f"first-order marching did not converge at t = {when:g} in {max_iter} Newton iterations",
                           history)


def _iterate(model, KF, t, y0, tol, max_iter):
    """The paper's algorithm (Section 5): sweeps over the whole history until nothing changes."""
    y = y0.copy()
    scale = np.maximum(np.abs(y0), 1e-300)
    history = []
    for sweep in range(1, max_iter + 1):
        theta = volterra.K_inv(_g(y).T, t, model.chi).T
        new, A = _update(y, theta, KF, model)
        history.append(float(np.max(np.abs(new - y) / scale)))
        y = new
        if history[-1] < tol:
            theta = volterra.K_inv(_g(y).T, t, model.chi).T
            return y, _shape(y, theta, model), theta, np.full(t.size, sweep)
        if sweep > 3 and history[-1] > history[-2] > history[-3]:
            break
    raise ConvergenceError(f"the Section 5 iteration did not converge in {len(history)} sweeps (it converges "
                           f"only while the eps terms are a contraction; try method='marching' or a smaller eps)",
                           history)


def solve(model: ContactModel, load: PiecewiseLinearLoad, t, method: str = "marching",
          tol: float = 1e-10, max_iter: int = 50) -> FirstOrderSolution:
    """First-order solution on the grid ``t`` (which must start at 0: the memory terms integrate from there).

    ``method="marching"``: causal time marching, one Newton solve per step (K^{-1} is a Volterra
    operator, so step n needs only the past). ``method="iteration"``: the paper's Section 5
    algorithm, a fixed point over the whole history started from the zero-order solution. Both
    solve the same discrete equations. Raises :class:`ValidityError` when the solution leaves the
    ansatz's regime (an unbounded or shrinking zone, a negative pressure, no positive beta^2 and eta), warns
    (:class:`AccuracyWarning`) when its estimated error (:attr:`FirstOrderSolution.error_estimate`) exceeds
    :data:`ACCURACY_WARN`, and raises
    :class:`ConvergenceError` when a solver fails.
    """
    t = problem.check(model, load, t, from_zero=True)
    if not isinstance(method, str):
        raise TypeError(f"method must be a string, 'marching' or 'iteration', got {type(method).__name__}")
    if method not in ("marching", "iteration"):
        raise ValueError(f"method = {method!r} is not one of 'marching', 'iteration'")
    tol = inputs.tolerance("tol", tol)
    max_iter = inputs.iterations("max_iter", max_iter)
    # measured: 3.3 kB a time step at 1e4 and 4e4 steps, most of it the checks of _validate (tests/test_memory.py)
    inputs.memory(4500.0 * t.size, "the first-order solution on this time grid")
    KF = load.K(t, model.chi)
    y0 = _zero_order_start(model, load, t)
    if method == "marching":
        y, A, theta, iterations = _march(model, KF, t, y0, tol, max_iter, load.breakpoints)
    else:
        y, A, theta, iterations = _iterate(model, KF, t, y0, tol, max_iter)
    sol = FirstOrderSolution(model, load, t, method, y[0], y[1], y[2], A,
                             dict(zip(("20", "22", "40", "42", "44"), theta, strict=True)), iterations)
    _validate(sol)
    return sol


def _validate(sol: FirstOrderSolution) -> None:
    """The checks of a solved history: the zone grows, the pressure is non-negative, and the estimated error of the
    approach is said when large. An unbounded zone is refused earlier, where it arises (:func:`cartilage.zone.radius2`):
    only a correction that closes the gap (eps Q1 > 0 on the boundary) can open the zone, never one that widens it."""
    R2 = sol.B[:, None] * zone.radius2(sol.beta, sol.model.eps * sol.A)
    shrink = np.diff(R2, axis=0) < -1e-8 * R2[1:]  # well above the solver tolerance
    if np.any(shrink):
        k = int(np.argmax(np.any(shrink, axis=1))) + 1
        raise ValidityError(f"the first-order contact zone shrinks at t = {sol.t[k]:g}; the model assumes a "
                            f"growing zone (monotone)", f"reduce |eps| (eps = {sol.model.eps:g})")
    psi = zone.PSI[::4]
    fractions = np.array([0.0, 0.5, 0.8, 0.95])
    r = fractions[:, None] * np.sqrt(zone.radius2(sol.beta[-1], sol.model.eps * sol.A[:, -1], psi))[None, :]
    b = np.sqrt(sol.B[-1])
    P = sol.pressure(b * r * np.cos(psi), b * r * np.sin(psi) / sol.beta[-1])
    if P.min() < -1e-9 * max(P.max(), 1e-300):
        k = int(np.argmin(P.min(axis=(1, 2))))
        raise ValidityError(f"the first-order pressure is negative (min {P.min():.3g}) at t = {sol.t[k]:g}: the "
                            f"tangential correction is too large for the first-order form of the pressure",
                            f"reduce |eps| (eps = {sol.model.eps:g})")
    estimate = sol.error_estimate
    worst = int(np.argmax(estimate))
    if estimate[worst] > ACCURACY_WARN:
        warnings.warn(f"first order: its approach may be off by about {100 * estimate[worst]:.0f} % at t = "
                      f"{sol.t[worst]:g} (it misses the identity delta01, which the full problem satisfies exactly, by "
                      f"that much; above {100 * ACCURACY_WARN:.0f} % the book calls the first order doubtful)",
                      AccuracyWarning, stacklevel=3)


def _solution(sol):
    if not isinstance(sol, FirstOrderSolution):
        raise TypeError(f"sol must be a cartilage.first_order.FirstOrderSolution, got {type(sol).__name__}")


def consistency(sol: FirstOrderSolution) -> dict:
    """Residuals of the paper's extra relations on a first-order solution, relative to their terms.

    ``varepsilon_1``: ``delta - A_10/A_00 - 2 (1 + e2^2) eps F / A_00`` over the first-order zone,
    relative to delta. ``rel2aaa``: ``2 (1+e2^2) K^2 F - mu K(A_11 - delta A_01)
    - (eps/2) mu^2 (A_12 - delta A_02)``, relative to its first term. Both vanish at eps = 0 and are
    consequences of the system up to the order of the approximation.
    """
    _solution(sol)
    m, t = sol.model, sol.t
    F = sol.load(t)
    A00, A10 = sol.moment(0, 0), sol.moment(1, 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        eps1 = np.where(sol.B > 0, (sol.delta - A10 / A00 - 2 * (1 + m.e2**2) * m.eps * F / A00)
                        / np.where(sol.delta > 0, sol.delta, 1.0), 0.0)
    KF = sol.load.K(t, m.chi)
    K2F = volterra.K(KF, t, m.chi)
    lhs = 2 * (1 + m.e2**2) * K2F
    rhs = (m.mu * volterra.K(sol.moment(1, 1) - sol.delta * sol.moment(0, 1), t, m.chi)
           + 0.5 * m.eps * m.mu**2 * (sol.moment(1, 2) - sol.delta * sol.moment(0, 2)))
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.where(lhs > 0, (lhs - rhs) / np.where(lhs > 0, lhs, 1.0), 0.0)
    return {"varepsilon_1": eps1, "rel2aaa": rel}


def eqfp_residual(sol: FirstOrderSolution, x1: float, x2: float, k: int, h: float = 2e-3) -> float:
    """Residual of ``EqFP_new`` for the returned P^(1) at (x1, x2) and time index k, relative to mu delta.

    Since the zone grows, ``K Delta P = Delta p`` with ``p = K P``, so the residual is
    ``Delta p - mu (Psi_1 - delta) + eps mu grad Psi_2 . grad P``: p from the ansatz, P from
    :meth:`FirstOrderSolution.pressure` (critical times included), derivatives by fourth-order
    central differences of step h. It measures how well the first-order solution solves the full
    equation, independently of how it was computed.
    """
    _solution(sol)
    x1, x2 = inputs.number("x1", x1), inputs.number("x2", x2)
    k = inputs.integer("k", k, -sol.t.size, sol.t.size - 1) % sol.t.size
    h = inputs.in_range("h", h, 0.0, valid="> 0", open_low=True)
    m = sol.model
    lap = np.array([-1, 16, -30, 16, -1]) / (12 * h * h)
    d1 = np.array([1, -8, 0, 8, -1]) / (12 * h)
    off = np.arange(-2, 3) * h
    X1 = np.concatenate([x1 + off, np.full(5, x1)])
    X2 = np.concatenate([np.full(5, x2), x2 + off])
    q = sol.polynomial(X1, X2)[k]
    if q.min() <= 0:
        raise ValueError(f"(x1, x2) = ({x1:g}, {x2:g}) with its stencil of step h = {h:g} must lie inside the "
                         f"first-order contact zone at t = {sol.t[k]:g} (the equation EqFP_new holds only there)")
    p = sol.eta_hat[k] * sol.B[k] ** 2 * q * q
    P = sol.pressure(X1, X2, t=[sol.t[k]])[0]
    grad = 2 * x1 * (d1 @ P[:5]) + 2 * m.e2**2 * x2 * (d1 @ P[5:])
    r = lap @ p[:5] + lap @ p[5:] - m.mu * (m.Psi1(x1, x2) - sol.delta[k]) + m.eps * m.mu * grad
    return r / (m.mu * sol.delta[k])
