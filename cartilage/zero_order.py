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

The pressure is ``P = K^{-1} p`` (``P_0_K_inv``). A point enters the contact zone at its critical time
t_* (``F_t_ast``) and p vanishes there before, so the memory integral of ``K_inv`` runs from t_*
(``P_0_fin2``); for points of the initial zone t_* = 0 (``P_0_fin1``). Since ``K P = p`` means
``P' + chi P = p'``, the library evaluates the equivalent form

    P(x, t) = p(x, 0) exp(-chi t) + int_{t_*}^t dp/dtau(x, tau) exp(-chi (t - tau)) dtau,

whose integrand is non-negative (the zone grows, so p grows): P >= 0 holds by construction, without
the cancellation of two large terms in ``P_0_fin2``, and the integral only needs the window of about
``40 / chi`` before t where the kernel is not negligible, so late times cost what early ones do. It is
evaluated by Gauss-Legendre quadrature in the variable ``v = b0(tau)^2``, in which the integrand is
smooth even where b0 grows like tau^(1/6) (a ramp from zero), split at the times where dF/dt jumps.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import inputs, moments, problem, relations
from .loads import PiecewiseLinearLoad
from .model import LIMITS, ContactModel

__all__ = ["beta0", "b0_from_KF", "eta0", "delta0", "ZeroOrderSolution", "solve"]

_GAUSS_NODES = 6
_gauss_u, _gauss_w = np.polynomial.legendre.leggauss(_GAUSS_NODES)
#: the memory integral keeps the last (WINDOW + log(1 + chi t)) / chi of the history: what lies before is
#: damped below exp(-WINDOW) of the current p, far below rounding relative to P
WINDOW = 40.0
#: quadrature intervals per relaxation time 1/chi inside that window
PER_RELAXATION_TIME = 4


def beta0(e1):
    """Axis ratio of the zero-order ellipse, the positive root of ``beta_0`` (``beta_0_sol``).

    ``beta0 = sqrt(((e1^2 - 1) + sqrt(e1^4 + 34 e1^2 + 1)) / 6)``, for e1 in (0, 1], in the rationalised form of
    :func:`cartilage.relations.beta0`. The ellipse has semi-axis b0 along x1 and b0/beta0 >= b0 along x2.
    """
    low, high, valid = LIMITS["e1"]
    e1 = inputs.real_array("e1", e1, valid)
    bad = (e1 < low) | (e1 > high)
    if np.any(bad):
        inputs.require(False, "e1", float(e1[bad].ravel()[0]), valid)
    return relations.beta0(e1, sqrt=np.sqrt)


def _kappa(model: ContactModel, beta: float) -> float:
    """K F = kappa * b0^6: the zero-order force-size law, from ``load`` and ``ee_2_0``."""
    return relations.kappa(model.mu, beta)


def _model(model):
    if not isinstance(model, ContactModel):
        raise TypeError(f"model must be a cartilage.ContactModel, got {type(model).__name__}")
    return model


def _b2(KF, kappa):
    """b0^2 for a given K F: the one definition of the zone's size, shared by ``solve`` and the pressure."""
    return np.cbrt(KF / kappa)


def b0_from_KF(KF, model: ContactModel):
    """Semi-axis b0 along x1 for a given K F (equivalent to ``b_0(t)``)."""
    KF = inputs.non_negative("KF", KF)
    return np.sqrt(_b2(KF, _kappa(_model(model), float(beta0(model.e1)))))


def eta0(b, model: ContactModel):
    """Amplitude of p = K P at the centre, ``ee_2_0``: ``mu b0^4 / (4 (3 + beta0^2))``."""
    b = inputs.non_negative("b", b)
    beta = beta0(_model(model).e1)
    return model.mu * relations.peak_factor(beta) * b**4


def delta0(b, model: ContactModel):
    """Contact approach, first form of ``delta_0``: ``(1 + beta0^2)/(3 + beta0^2) b0^2``."""
    b = inputs.non_negative("b", b)
    beta = beta0(_model(model).e1)
    return relations.approach_factor(beta) * b**2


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

    def _s(self, x1, x2):
        """``s = x1^2 + beta0^2 x2^2``, the elliptic radius squared, for finite points; and their shape."""
        x1 = inputs.real_array("x1", x1)
        x2 = inputs.real_array("x2", x2)
        try:
            x1, x2 = np.broadcast_arrays(x1, x2)
        except ValueError:
            raise ValueError(f"x1 and x2 must broadcast to one shape, got {x1.shape} and {x2.shape}") from None
        beta = float(self.beta[0])
        return x1**2 + beta**2 * x2**2

    def _times(self, t):
        return self.t if t is None else problem.check(self.model, self.load, t)

    def _size(self, times):
        """b0(t)^2 at the given times, as :func:`solve` computes it."""
        return _b2(self.load.K(times, self.model.chi), _kappa(self.model, float(self.beta[0])))

    def t_star(self, x1, x2):
        """Critical time at which the zone reaches (x1, x2) (``F_t_ast``); 0 inside the initial zone, inf if never."""
        beta = float(self.beta[0])
        with np.errstate(over="ignore"):
            y = _kappa(self.model, beta) * self._s(x1, x2) ** 3
        if not np.all(np.isfinite(y)):
            raise ValueError("(x1, x2) lies so far from the zone (x1^2 + beta0^2 x2^2 up to "
                             f"{float(np.max(self._s(x1, x2))):.3g}) that its critical time overflows double "
                             "precision; the model reaches only chi t <= 1e12")
        return self.load.K_inverse(y, self.model.chi)

    def in_zone(self, x1, x2, t=None):
        """Whether (x1, x2) lies inside omega_0(t) (``contact_0``, strictly), shape ``(len(t),) + points``.

        This is the membership test of :meth:`pressure`: the pressure is exactly 0 wherever it is False.
        """
        s_all = self._s(x1, x2)
        times = self._times(t)
        return s_all[None] < self._size(times).reshape((-1,) + (1,) * s_all.ndim)

    def pressure(self, x1, x2, t=None):
        """Zero-order pressure P^(0)(x, t), shape ``(len(t),) + broadcast(x1, x2).shape``.

        ``P = K^{-1}(eta0 Q^2)`` inside the current zone (``P_0_K_inv``, ``P_0_fin1``, ``P_0_fin2``), in the
        form ``p(x, 0) exp(-chi t) + int_{t_*}^t p'(x, tau) exp(-chi (t - tau)) dtau`` (module docstring),
        and exactly 0 outside it (``pressure``; the test is :meth:`in_zone`). ``t`` defaults to the
        solution's time grid; any times >= 0 with chi t <= 1e12 are allowed, the solution being closed form.
        """
        times = self._times(t)
        s_all = self._s(x1, x2)
        s, inverse = np.unique(s_all.ravel(), return_inverse=True)
        inputs.memory(8.0 * times.size * (s_all.size + 8 * s.size), "the zero-order pressure at these points and times")
        model, beta = self.model, float(self.beta[0])
        kappa = _kappa(model, beta)
        C = model.mu * relations.peak_factor(beta)  # eta0 Q^2 = C (b0^2 - s)^2
        b2 = self._size(times)[:, None]  # b0(t)^2, a column per time
        inside = s[None, :] < b2
        if model.chi == 0:
            P = np.where(inside, C * (b2 - s[None, :]) ** 2, 0.0)
        else:
            v0 = float(self._size(0.0))
            start = C * np.clip(v0 - s, 0.0, None) ** 2 * np.exp(-model.chi * times)[:, None]  # p(x, 0) e^{-chi t}
            growth = 2.0 * C * self._growth(s, times, b2[:, 0], kappa)
            P = np.where(inside, start + growth, 0.0)
        return P[:, inverse].reshape(times.shape + s_all.shape)

    def s_rule(self, nodes: int = 24):
        """Gauss rules in ``s = x1^2 + beta0^2 x2^2`` over [0, b0(t)^2] at every t: a list of (nodes, weights).

        P depends on x through s only and is not smooth where s = b0(t_i)^2 at t = 0 and at the load's
        breakpoints, so the interval is split there; and late in a creep the points that entered the zone within
        the last few relaxation times 1/chi keep much of their elastic pressure while the rest has relaxed, a
        boundary layer of width ~ 1/(3 chi t) of b0^2 at the rim: cuts at the points that entered at t - m/chi,
        m = 1/4, 1/2, ..., 64, resolve it. Each piece gets a Gauss-Legendre rule with ``nodes`` points.
        """
        nodes = inputs.integer("nodes", nodes, 1, 1000)
        beta, chi = float(self.beta[0]), self.model.chi
        kinks = np.cbrt(self.load.K(np.append(0.0, self.load.breakpoints[self.load.breakpoints < self.t.max()]),
                                    chi) / _kappa(self.model, beta))
        with np.errstate(over="ignore"):  # a subnormal chi: the lags are beyond every time, the cuts at 0
            lags = 2.0 ** np.arange(-2, 7) / chi if chi > 0 else np.zeros(0)
        u, w = np.polynomial.legendre.leggauss(nodes)
        rules = []
        for t, b in zip(self.t, self.b, strict=True):
            recent = self._size(np.clip(t - lags, 0.0, None)) if lags.size else np.zeros(0)
            cuts = np.unique(np.clip(np.concatenate(([0.0, b * b], kinks, recent)), 0.0, b * b))
            half = 0.5 * np.diff(cuts)[:, None]
            rules.append(((0.5 * (cuts[1:] + cuts[:-1])[:, None] + half * u[None, :]).ravel(),
                          (half * w[None, :]).ravel()))
        return rules

    def pressure_integral(self, f, nodes: int = 24, angles: int = 64) -> np.ndarray:
        """``iint f P dx`` over omega_0(t) at every t, for a weight f(x1, x2) even in x1 and in x2.

        In elliptic polar coordinates ``x1 = sqrt(s) cos(th)``, ``x2 = sqrt(s) sin(th) / beta0``,
        ``dx = ds dth / (2 beta0)``; P depends on s only. The rule in s is :meth:`s_rule`, the rule in th the
        midpoint rule with ``angles`` points, exact for a polynomial weight of degree below ``angles``.
        """
        angles = inputs.integer("angles", angles, 4, 10**5)
        beta = float(self.beta[0])
        th = (np.arange(angles) + 0.5) * 2 * np.pi / angles
        out = np.empty_like(self.t)
        for k, (s, w) in enumerate(self.s_rule(nodes)):
            P = self.pressure(np.sqrt(s), 0.0, t=[self.t[k]])[0]
            r = np.sqrt(s)[:, None]
            angular = np.asarray(f(r * np.cos(th), r * np.sin(th) / beta), dtype=float)
            angular = np.broadcast_to(angular, (s.size, th.size)).sum(axis=1) * (2 * np.pi / angles)
            out[k] = np.sum(w * P * angular) / (2 * beta)
        return out

    def force(self, nodes: int = 24) -> np.ndarray:
        """``iint P dx`` over omega_0(t) by quadrature (:meth:`pressure_integral` with f = 1), at every t: a check of
        equilibrium ``load`` (tests/test_zero_order.py: 1e-10 of F up to chi t = 1e6)."""
        return self.pressure_integral(lambda x1, x2: 1.0, nodes=nodes, angles=4)

    @property
    def peak(self) -> np.ndarray:
        """P(0, t), the pressure at the centre."""
        return self.pressure(0.0, 0.0)

    def moment(self, k: int, l: int) -> np.ndarray:
        """``A_{k,l}`` (``IntPhi_kl``) over the ellipse at every t, closed form (``A_{kl}_int_fin``)."""
        return moments.A(k, l, self.b, self.beta, self.model.e1, self.model.e2)

    def semi_axes(self) -> np.ndarray:
        """The zone's semi-axes along x1 and x2 at every t: b0 and b0 / beta0, shape ``(len(t), 2)``."""
        return np.stack([self.b, self.b / self.beta], axis=1)

    def at(self, t) -> ZeroOrderSolution:
        """The same solution at other times (a closed form is not bound to a grid)."""
        return solve(self.model, self.load, t)

    def _growth(self, s, times, b2, kappa):
        """int_{max(s, v0)}^{b0(t)^2} (v - s) exp(-chi (t - tau(v))) dv for every (time, s) inside the zone.

        This is ``int_{t_*}^t p'(tau) exp(-chi (t - tau)) dtau / (2 C)`` in the variable v = b0(tau)^2, with
        p = C (v - s)^2, so dp = 2 C (v - s) dv: two moments of the weight w = exp(-chi (t - tau(v))).

        The v-axis is cut at every s, every b0(t)^2, every load breakpoint, a background partition and,
        before each requested time t, at PER_RELAXATION_TIME points per 1/chi over the window where the
        kernel matters; each cut carries its time tau. Each interval gets a 6-point Gauss-Legendre rule:
        in v where the interval is close to the load's onset (where b0 may grow like tau^(1/6)), in tau elsewhere
        (where v(tau) is smooth and tau is known to full precision, so that t - tau, and with it the kernel,
        stays accurate however late t is). The moments at the cuts are discounted cumulative sums over the
        intervals below. Every s that enters inside a window is a cut, so each of its integrals starts
        exactly at its own t_*; an s that entered before every window starts between cuts, which costs
        nothing visible: the part of its integral that the lookup misses lies before the window. The sum of
        non-negative terms is formed as a difference of cumulative sums, which can leave a negative rounding
        error; it is clipped at 0.
        """
        chi, load = self.model.chi, self.load
        v_of = lambda tau: _b2(load.K(tau, chi), kappa)  # noqa: E731
        tau_of = lambda v: load.K_inverse(kappa * v**3, chi)  # noqa: E731
        v_start, v_top = float(v_of(0.0)), float(b2.max())
        if v_top <= v_start:
            return np.zeros((times.size, s.size))
        E, tau_E = _cuts(s, times, b2, v_start, v_top, v_of, tau_of, load, chi)
        G = _discounted_cumsum(_interval_moments(E, tau_E, v_of, tau_of, load, chi, kappa), tau_E, chi)
        # G[m, i]: the m-th moment of w over [v_start, E_i], at time tau_E_i; the moments over [max(s, v0), b0(t)^2]
        # at each requested time follow by discounting from the cuts at b0(t)^2 and at s
        i_top = np.searchsorted(E, b2)
        i_s = np.searchsorted(E, np.clip(s, v_start, v_top))  # s >= v_top is never inside
        decay_top = np.exp(-chi * (times - tau_E[i_top]))[:, None]
        decay_s = np.exp(-chi * np.clip(times[:, None] - tau_E[i_s][None, :], 0.0, None))
        M = [decay_top * G[m, i_top][:, None] - decay_s * G[m, i_s][None, :] for m in range(2)]
        inside = s[None, :] < b2[:, None]
        return np.where(inside, np.clip(M[1] - s[None, :] * M[0], 0.0, None), 0.0)


def _cuts(s, times, b2, v_start, v_top, v_of, tau_of, load, chi):
    """The cuts of the v-axis for :meth:`ZeroOrderSolution._growth`, sorted, with their times: (E, tau_E)."""
    t_top = float(times.max())
    # the lattice's spacing: a quarter relaxation time, but no coarser than a 64th of the history (tiny chi)
    step = min(1.0 / (PER_RELAXATION_TIME * chi), t_top / 64.0) if t_top > 0 else 1.0
    with np.errstate(over="ignore"):  # a subnormal chi: the window is the whole history
        window = (WINDOW + np.log1p(chi * times)) / chi
    first = np.floor(np.maximum(times - window, 0.0) / step)
    last = np.ceil(times / step)
    lattice = np.unique(np.concatenate([np.arange(a, b + 1) for a, b in zip(first, last, strict=True)])) * step
    lattice = np.minimum(lattice, t_top)
    # an s needs to be a cut only where it enters the zone inside some window; an earlier entry is forgotten
    window_start = v_of(first * step)
    recent = s[np.any((s[None, :] >= window_start[:, None]) & (s[None, :] < b2[:, None]), axis=0)]
    background = np.linspace(v_start, v_top, 65)
    breaks = load.breakpoints[load.breakpoints < t_top]
    # cuts with their times: first those whose time is exact, then those whose time is computed from v
    tau_cut = np.concatenate(([0.0], times, breaks, lattice, tau_of(recent), tau_of(background)))
    v_cut = np.concatenate(([v_start], b2, v_of(breaks), v_of(lattice), recent, background))
    exact = np.concatenate((np.ones(1 + times.size + breaks.size + lattice.size, bool),
                            np.zeros(recent.size + background.size, bool)))
    keep = (v_cut >= v_start) & (v_cut <= v_top)
    # no cut lies after the last requested time; K_inverse can overshoot where K F is flat (chi -> 0)
    v_cut, tau_cut, exact = v_cut[keep], np.clip(tau_cut[keep], 0.0, t_top), exact[keep]
    # sorted by v, then by tau: where v stays constant (chi -> 0 under a held load) the cuts at different times
    # are all kept, so no interval hides a kink of the load; zero-length intervals in v add nothing
    order = np.lexsort((tau_cut, ~exact, v_cut))
    v_cut, tau_cut = v_cut[order], tau_cut[order]
    distinct = np.concatenate(([True], (np.diff(v_cut) > 0) | (np.diff(tau_cut) > 0)))
    return v_cut[distinct], np.maximum.accumulate(tau_cut[distinct])


def _interval_moments(E, tau_E, v_of, tau_of, load, chi, kappa):
    """The two moments int v^m w dv (m = 0, 1) over each interval between cuts, discounted to its right end:
    shape (2, len(E) - 1). Gauss nodes in v near the onset of contact (where v grows like a cube root of the time
    since), in tau elsewhere: there v(tau) is analytic in a disc of at least 8 interval lengths around the
    interval."""
    half_v, half_t = 0.5 * np.diff(E)[:, None], 0.5 * np.diff(tau_E)[:, None]
    in_tau = (tau_E[:-1, None] - load.onset >= 8.0 * 2.0 * half_t) & (half_t > 0)
    tau_nodes = 0.5 * (tau_E[1:] + tau_E[:-1])[:, None] + half_t * _gauss_u[None, :]
    v_nodes = 0.5 * (E[1:] + E[:-1])[:, None] + half_v * _gauss_u[None, :]
    tau = np.where(in_tau, tau_nodes, np.clip(tau_of(v_nodes), tau_E[:-1, None], tau_E[1:, None]))
    v = np.where(in_tau, v_of(tau_nodes), v_nodes)
    safe_v = np.where(in_tau, v, 1.0)
    jacobian = np.where(in_tau, half_t * load.dK(tau_nodes, chi) / (3.0 * kappa * safe_v * safe_v), half_v)
    # the rule's weights times w, discounted to the right end of each interval (exponents <= 0); in tau the
    # distance to the right end is taken from the rule, not from the node, whose rounding grows with tau
    before_end = np.where(in_tau, half_t * (1.0 - _gauss_u[None, :]), tau_E[1:, None] - tau)
    phi = jacobian * _gauss_w[None, :] * np.exp(-chi * before_end)
    return np.stack([(phi * v**m).sum(axis=1) for m in range(2)])


def _discounted_cumsum(D, tau_E, chi, max_exponent=600.0):
    """G[:, 0] = 0, G[:, i+1] = exp(-chi (tau_E[i+1] - tau_E[i])) G[:, i] + D[:, i], vectorised.

    The recurrence is summed in blocks over which chi * (tau range) <= ``max_exponent`` so
    that the exponentials neither overflow nor underflow; a single step longer than that is its own block.
    """
    G = np.zeros((D.shape[0], tau_E.size))
    start = 0
    while start < tau_E.size - 1:
        stop = int(np.searchsorted(tau_E, tau_E[start] + max_exponent / chi, side="right")) - 1
        if stop <= start:
            G[:, start + 1] = np.exp(-chi * (tau_E[start + 1] - tau_E[start])) * G[:, start] + D[:, start]
            start += 1
            continue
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
    t = problem.check(model, load, t)
    KF = load.K(t, model.chi)
    beta = np.full_like(t, float(beta0(model.e1)))
    b = np.sqrt(_b2(KF, _kappa(model, beta[0])))
    return ZeroOrderSolution(model, load, t, b, beta, eta0(b, model), delta0(b, model), KF)
