"""The zero-order (eps = 0) solution in closed form (Section 4.1).

At eps = 0, ``EqFP_new`` becomes ``zero``. With ``p = K P`` (``new_unknown``)
and a non-decreasing load, p solves the Poisson problem ``Poisson`` with
p = dp/dn = 0 on the boundary; the quartic ansatz ``repr_0_1``

    p(x, t) = eta0(t) * (1 - x1^2/b0^2 - beta0^2 x2^2/b0^2)^2

satisfies it exactly when the coefficient equations ``p_0_equ1``..``p_0_equ3``
hold, i.e. ``ee_1_0``, ``ee_2_0``, ``ee_3_0``. They give

* the axis ratio ``beta0(e1)`` from the biquadratic ``beta_0`` (``beta_0_sol``),
  constant in time;
* ``eta0 = mu b0^4 / (4 (3 + beta0^2))`` (``ee_2_0``) and
  ``delta0 = (1 + beta0^2)/(3 + beta0^2) * b0^2`` (``delta_0``);
* ``b0(t)`` from equilibrium ``load``: since K commutes with the integral over
  the growing zone, ``K F = iint p dx = pi eta0 b0^2 / (3 beta0)``, so

      b0^6 = 12 beta0 (3 + beta0^2) K F(t) / (mu pi).

  The paper's ``b_0(t)`` writes the same b0 through ``a_0(0)_sol`` with a
  factor that contains e2; by ``beta_0`` that factor equals the one above for
  every e2 (``tests/test_zero_order.py`` checks it).

The zero-order solution therefore depends on e1, mu, chi and the load only:
neither on e2 nor on eps.

The pressure is ``P = K^{-1} p`` (``P_0_K_inv``). A point enters the contact
zone at its critical time t_* (``F_t_ast``) and p vanishes there before, so
the memory integral of ``K_inv`` runs from t_* (``P_0_fin2``); for points of
the initial zone t_* = 0 (``P_0_fin1``). It is evaluated by Gauss-Legendre
quadrature in the variable ``v = b0(tau)^2``, in which the integrand is smooth
even where b0 grows like tau^(1/6) (a ramp from zero), split at the times where
dF/dt jumps.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import inputs
from .loads import PiecewiseLinearLoad
from .model import ContactModel

__all__ = ["beta0", "b0_from_KF", "eta0", "delta0", "ZeroOrderSolution", "solve"]

_GAUSS_NODES = 6
_gauss_u, _gauss_w = np.polynomial.legendre.leggauss(_GAUSS_NODES)


def beta0(e1):
    """Axis ratio of the zero-order ellipse, the positive root of ``beta_0`` (``beta_0_sol``).

    ``beta0 = sqrt(((e1^2 - 1) + sqrt(e1^4 + 34 e1^2 + 1)) / 6)``, for e1 in (0, 1].
    The ellipse has semi-axis b0 along x1 and b0/beta0 >= b0 along x2.
    """
    e1 = np.asarray(e1, dtype=float)
    if np.any(~np.isfinite(e1)) or np.any(e1 <= 0) or np.any(e1 > 1):
        raise ValueError("e1 is outside its valid range: e1 must be in (0, 1] (A >= B)")
    e1sq = e1 * e1
    return np.sqrt(((e1sq - 1.0) + np.sqrt(e1sq * e1sq + 34.0 * e1sq + 1.0)) / 6.0)


def _kappa(model: ContactModel, beta: float) -> float:
    """K F = kappa * b0^6: the zero-order force-size law, from ``load`` and ``ee_2_0``."""
    return model.mu * np.pi / (12.0 * beta * (3.0 + beta * beta))


def b0_from_KF(KF, model: ContactModel):
    """Semi-axis b0 along x1 for a given K F (equivalent to ``b_0(t)``)."""
    KF = np.asarray(KF, dtype=float)
    if np.any(KF < 0):
        raise ValueError("K F must be >= 0 (a non-negative load)")
    return np.cbrt(KF / _kappa(model, float(beta0(model.e1)))) ** 0.5


def eta0(b, model: ContactModel):
    """Amplitude of p = K P at the centre, ``ee_2_0``: ``mu b0^4 / (4 (3 + beta0^2))``."""
    beta = beta0(model.e1)
    return model.mu * np.asarray(b, dtype=float) ** 4 / (4.0 * (3.0 + beta * beta))


def delta0(b, model: ContactModel):
    """Contact approach, first form of ``delta_0``: ``(1 + beta0^2)/(3 + beta0^2) b0^2``."""
    beta = beta0(model.e1)
    return (1.0 + beta * beta) / (3.0 + beta * beta) * np.asarray(b, dtype=float) ** 2


@dataclass(frozen=True)
class ZeroOrderSolution:
    """The zero-order solution on a time grid; arrays are indexed like ``t``.

    Attributes
    ----------
    b : semi-axis along x1 (``b_0(t)``); the x2 semi-axis is ``b / beta``.
    beta : axis ratio (``beta_0_sol``), constant in time.
    eta : ``eta_0_fin``; ``delta`` : contact approach (``delta_0``);
    KF : the load's image ``K F(t)`` (``Operator``).
    """

    model: ContactModel
    load: PiecewiseLinearLoad
    t: np.ndarray
    b: np.ndarray
    beta: np.ndarray
    eta: np.ndarray
    delta: np.ndarray
    KF: np.ndarray = field(repr=False)

    @property
    def area(self) -> np.ndarray:
        """Contact area ``A_00 = pi b0^2 / beta0``."""
        return np.pi * self.b**2 / self.beta

    def t_star(self, x1, x2):
        """Critical time at which the zone reaches (x1, x2) (``F_t_ast``); 0 inside the initial zone."""
        beta = float(self.beta[0])
        s = np.asarray(x1, dtype=float) ** 2 + beta**2 * np.asarray(x2, dtype=float) ** 2
        return self.load.K_inverse(_kappa(self.model, beta) * s**3, self.model.chi)

    def pressure(self, x1, x2, t=None):
        """Zero-order pressure P^(0)(x, t), shape ``(len(t),) + broadcast(x1, x2).shape``.

        ``P = eta0 Q^2 - chi int_{t_*}^t eta0(tau) Q(x, tau)^2 exp(-chi (t - tau)) dtau``
        inside the current zone (``P_0_fin1``, ``P_0_fin2``) and 0 outside it
        (``pressure``). ``t`` defaults to the solution's time grid; any
        non-negative times are allowed, the solution being closed form.
        """
        times = self.t if t is None else inputs.times(t)
        x1, x2 = np.broadcast_arrays(np.asarray(x1, dtype=float), np.asarray(x2, dtype=float))
        beta = float(self.beta[0])
        s_all = x1**2 + beta**2 * x2**2
        s, inverse = np.unique(s_all.ravel(), return_inverse=True)
        model, load = self.model, self.load
        kappa = _kappa(model, beta)
        C = model.mu / (4.0 * (3.0 + beta * beta))  # eta0 Q^2 = C (b0^2 - s)^2
        b2 = np.cbrt(load.K(times, model.chi) / kappa)[:, None]  # b0(t)^2, column per time
        inside = s[None, :] < b2
        P = np.where(inside, C * (b2 - s[None, :]) ** 2, 0.0)
        if model.chi > 0:
            P = P - model.chi * C * self._memory(s, times, b2, kappa, inside)
        return P[:, inverse].reshape(times.shape + s_all.shape)

    def force(self, nodes: int = 24) -> np.ndarray:
        """``iint P dx`` over omega_0(t) by quadrature, at every t: a check of equilibrium ``load``.

        P depends on x through ``s = x1^2 + beta0^2 x2^2`` only and ``dx = (pi / beta0) ds``;
        the s-integral is split where P is not smooth (s = b0(t_i)^2 at t = 0 and at the load's
        breakpoints) and each piece gets a Gauss-Legendre rule with ``nodes`` points.
        """
        beta, chi = float(self.beta[0]), self.model.chi
        kinks = np.cbrt(self.load.K(np.append(0.0, self.load.breakpoints[self.load.breakpoints < self.t.max()]),
                                    chi) / _kappa(self.model, beta))
        u, w = np.polynomial.legendre.leggauss(nodes)
        out = np.empty_like(self.t)
        for k, (t, b) in enumerate(zip(self.t, self.b, strict=True)):
            cuts = np.unique(np.clip(np.concatenate(([0.0, b * b], kinks)), 0.0, b * b))
            half = 0.5 * np.diff(cuts)[:, None]
            s = 0.5 * (cuts[1:] + cuts[:-1])[:, None] + half * u[None, :]
            P = self.pressure(np.sqrt(s), 0.0, t=[t])[0]
            out[k] = np.pi / beta * np.sum(half * P * w[None, :])
        return out

    def _memory(self, s, times, b2, kappa, inside):
        """int_{t_*}^t (b0(tau)^2 - s)^2 exp(-chi (t - tau)) dtau for every (time, s) inside the zone.

        In the variable v = b0(tau)^2 the integral is int_{max(s, v_start)}^{b0(t)^2} (v - s)^2 w(v) dv
        with w = exp(-chi (t - tau(v))) dtau/dv, smooth on each load piece. Expanding (v - s)^2 reduces
        it to three moments of w. The v-axis is cut at every s, every b0(t)^2, every load breakpoint and a
        background partition, each interval gets a Gauss-Legendre rule, and the moments at the cuts are
        discounted cumulative sums over the intervals below: every s is a cut, so each integral starts
        exactly at its own t_*.
        """
        chi, load = self.model.chi, self.load
        v_of = lambda tau: np.cbrt(load.K(tau, chi) / kappa)  # noqa: E731
        v_start, v_top = float(v_of(0.0)), float(b2.max())
        if v_top <= v_start:
            return np.zeros(inside.shape)
        t_top = float(times.max())
        n_tau = 64 + int(np.ceil(4.0 * chi * t_top))
        cuts = np.concatenate((
            [v_start, v_top], s, b2[:, 0], v_of(load.breakpoints[load.breakpoints < t_top]),
            np.linspace(v_start, v_top, 65), v_of(np.linspace(0.0, t_top, n_tau + 1)),
        ))
        E = np.unique(cuts[(cuts >= v_start) & (cuts <= v_top)])
        half = 0.5 * np.diff(E)[:, None]
        v = 0.5 * (E[1:] + E[:-1])[:, None] + half * _gauss_u[None, :]
        tau = load.K_inverse(kappa * v**3, chi)
        tau_E = load.K_inverse(kappa * E**3, chi)
        # phi(v) dv for the rule, discounted to the right end of its interval (exponents <= 0)
        phi = half * _gauss_w[None, :] * 3.0 * kappa * v * v / load.dK(tau, chi)
        phi = phi * np.exp(-chi * (tau_E[1:, None] - tau))
        D = np.stack([(phi * v**m).sum(axis=1) for m in range(3)])  # (3, n_intervals)
        G = _discounted_cumsum(D, tau_E, chi)  # (3, len(E)): moments of w over [v_start, E_i], at time tau_E_i
        i_top = np.searchsorted(E, b2[:, 0])
        i_s = np.searchsorted(E, np.clip(s, v_start, v_top))  # s >= v_top is never inside
        decay_top = np.exp(-chi * (times - tau_E[i_top]))[:, None]
        decay_s = np.exp(-chi * np.clip(times[:, None] - tau_E[i_s][None, :], 0.0, None))
        T = [decay_top * G[m, i_top][:, None] - decay_s * G[m, i_s][None, :] for m in range(3)]
        memory = T[2] - 2.0 * s[None, :] * T[1] + (s * s)[None, :] * T[0]
        return np.where(inside, memory, 0.0)


def _discounted_cumsum(D, tau_E, chi, max_exponent=600.0):
    """G[:, 0] = 0, G[:, i+1] = exp(-chi (tau_E[i+1] - tau_E[i])) G[:, i] + D[:, i], vectorised.

    The recurrence is summed in blocks over which chi * (tau range) <= ``max_exponent`` so
    that the exponentials neither overflow nor underflow.
    """
    G = np.zeros((D.shape[0], tau_E.size))
    start = 0
    while start < tau_E.size - 1:
        stop = int(np.searchsorted(tau_E, tau_E[start] + max_exponent / chi, side="right")) - 1
        stop = max(stop, start + 1)
        ref = tau_E[start]
        grow = np.exp(chi * (tau_E[start + 1 : stop + 1] - ref))
        G[:, start + 1 : stop + 1] = (G[:, start : start + 1] + np.cumsum(D[:, start:stop] * grow, axis=1)) / grow
        start = stop
    return G


def solve(model: ContactModel, load: PiecewiseLinearLoad, t) -> ZeroOrderSolution:
    """Zero-order solution of ``zero`` with ``Bound1``, ``Bound2``, ``load`` on the times ``t``.

    Assumes a non-decreasing load (``monotone``), which every
    :class:`~cartilage.loads.PiecewiseLinearLoad` guarantees. ``model.e2`` and
    ``model.eps`` are not used: the zero-order solution does not depend on them.
    """
    t = inputs.check(model, load, t)
    KF = load.K(t, model.chi)
    b = b0_from_KF(KF, model)
    beta = np.full_like(t, float(beta0(model.e1)))
    return ZeroOrderSolution(model, load, t, b, beta, eta0(b, model), delta0(b, model), KF)
