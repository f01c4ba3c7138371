"""Geometry of the first-order contact zone ``contact1``: {Q0 + eps Q1 >= 0}.

In the variables scaled with the semi-axis b, ``xi = x / b``, the zone is

    1 - xi1^2 - beta^2 xi2^2 + eps (A40 xi1^4 + A22 xi1^2 xi2^2 + A04 xi2^4) >= 0,

where ``A_ij = a_ij b^4`` (``Q0``, ``Q1``). In the elliptic polar coordinates of the zero-order
zone, ``xi1 = r cos(psi)``, ``xi2 = r sin(psi) / beta`` (Jacobian ``r / beta``), Q0 is ``1 - r^2``
and the boundary along each ray is the smallest positive root u = r^2 of

    1 - u + gamma(psi) u^2 = 0,   gamma = eps (A40 c^4 + A22 c^2 s^2 / beta^2 + A04 s^4 / beta^4),

with c = cos(psi), s = sin(psi). Where gamma <= 0 (the correction widens the gap) the ray has exactly one
positive root, whatever the size of gamma: the zone is bounded there. Where gamma > 0 (the correction closes the
gap) a root exists only while ``gamma < 1/4``; beyond it the quartic term closes the gap faster than the ellipse's
own term opens it, the zone has no edge on that ray and the first-order form has failed. ``|gamma|`` is the size of
eps Q1 relative to Q0 at the boundary: how far the zone departs from the ellipse.

Integrals over the zone are exact in r (the integrands are polynomials in u) and use the
midpoint rule in psi on [0, pi/2], which the zone's symmetry under x1 -> -x1 and x2 -> -x2 makes
spectrally accurate; in psi the integrands are smooth however slender the ellipse.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ValidityError", "PSI", "gamma", "radius2", "perturbation", "integral_p", "moment", "elliptic_polar"]

N_PSI = 32
#: midpoint nodes on [0, pi/2]; each carries the weight 4 * (pi/2) / N_PSI of the full circle
PSI = (np.arange(N_PSI) + 0.5) * (0.5 * np.pi / N_PSI)
_WEIGHT = 4 * (0.5 * np.pi / N_PSI)
_C2, _S2 = np.cos(PSI) ** 2, np.sin(PSI) ** 2
_BASIS = np.stack([_C2 * _C2, _C2 * _S2, _S2 * _S2])


class ValidityError(ValueError):
    """The first-order ansatz has left its regime of validity (the message says where and why).

    ``reason`` says what failed, ``remedy`` what the caller of the dimensionless API can change; a caller with
    other parameters (``cartilage.physical``) words its own remedy.
    """

    def __init__(self, reason: str, remedy: str = ""):
        super().__init__(f"{reason}; {remedy}" if remedy else reason)
        self.reason, self.remedy = reason, remedy


def gamma(beta, epsA, psi=None):
    """``gamma(psi)`` for each (beta, eps A): shape ``beta.shape + psi.shape`` (default: the nodes PSI).

    ``epsA`` is ``eps * (A40, A22, A04)`` stacked on axis 0 and broadcast with ``beta``.
    """
    b2 = np.asarray(beta, dtype=float) ** 2
    epsA = np.asarray(epsA, dtype=float)
    # the three coefficients first (cheap, beta-shaped), then one pass over the nodes
    if b2.ndim == 0:
        c = (float(epsA[0]), float(epsA[1] / b2), float(epsA[2] / (b2 * b2)))
    else:
        c = (epsA[0][..., None], (epsA[1] / b2)[..., None], (epsA[2] / (b2 * b2))[..., None])
    if psi is None:
        c4, cs, s4 = _BASIS
    else:
        c2, s2 = np.cos(psi) ** 2, np.sin(psi) ** 2
        c4, cs, s4 = c2 * c2, c2 * s2, s2 * s2
    return c[0] * c4 + c[1] * cs + c[2] * s4


def at(when) -> str:
    """`` at t = ...`` for messages, or nothing."""
    return "" if when is None else f" at t = {when:g}"


def _root(g, when):
    disc = 1.0 - 4.0 * g
    if disc.size and disc.min() <= 0:  # (no direction, no points: nothing is unbounded)
        raise ValidityError(
            f"the first-order contact zone is unbounded{at(when)}: along some direction the tangential correction "
            f"closes the gap faster than the curvature of the surfaces opens it, so the zone has no edge there (the "
            f"correction at the zone's edge reaches {float(np.max(g)):.3g} of the gap's own term; the edge exists "
            f"only below 0.25)", "reduce |eps|")
    return 2.0 / (1.0 + np.sqrt(disc))


def radius2(beta, epsA, psi=None, when=None):
    """Squared elliptic radius ``u(psi)`` of the zone boundary; raises :class:`ValidityError` if unbounded."""
    return _root(gamma(beta, epsA, psi), when)


def perturbation(beta, epsA):
    """``max_psi |gamma|``: the size of eps Q1 relative to Q0 at the boundary, how far the zone departs from the
    ellipse (the zone opens only where gamma > 0 reaches 1/4)."""
    return np.max(np.abs(gamma(beta, epsA)), axis=-1)


def integral_p(beta, epsA, when=None):
    """``iint (Q0 + eps Q1)^2 dxi`` over the scaled zone; ``iint p dx`` is ``eta_hat b^6`` times it."""
    g = gamma(beta, epsA)
    U = _root(g, when)
    # int_0^U (1 - u + g u^2)^2 du = U - U^2 + (1 + 2g) U^3/3 - g U^4/2 + g^2 U^5/5, which on the boundary,
    # where g U^2 = U - 1, is U (16 - 7 U + U^2) / 30 (tests/test_zone.py checks it); dxi = du dpsi / (2 beta)
    radial = U * (16.0 - U * (7.0 - U)) / 30.0
    return _WEIGHT * radial.sum(axis=-1) / (2.0 * np.asarray(beta, dtype=float))


def moment(k: int, l: int, B, beta, epsA, e1, e2):
    """``A_{k,l}`` (``IntPhi_kl``) over the zone in physical units; B = b^2."""
    beta = np.asarray(beta, dtype=float)
    U = radius2(beta, epsA) * np.asarray(B, dtype=float)[..., None]  # physical r^2 b^2 on each ray
    b2 = (beta * beta)[..., None]
    n = k + l
    angular = (_C2 + e1**2 * _S2 / b2) ** k * (_C2 + e2**2 * _S2 / b2) ** l
    return _WEIGHT * np.sum(U ** (n + 1) / (2 * n + 2) * angular, axis=-1) / beta


def elliptic_polar(x1, x2, B, beta):
    """Elliptic polar coordinates of physical points: ``r^2 = (x1^2 + beta^2 x2^2) / B`` and psi."""
    return (x1 * x1 + beta * beta * x2 * x2) / B, np.arctan2(beta * x2, x1)
