"""The formulas that map a joint in SI units onto the model, written once and evaluated twice.

:mod:`cartilage.physical` evaluates them on numbers (a :class:`~cartilage.physical.Joint`);
:func:`cartilage.symbolic.formulation.physical_zero_order` evaluates them on sympy symbols, and sympy prints the
result as the physical explorer's JavaScript. So the book's explorer and the library cannot disagree on a
formula: there is only one of each. They use arithmetic operators only (``sqrt`` and ``pi`` are passed in where
needed), so that numbers, numpy arrays and sympy expressions all go through.

Section 2 of the paper, with the corrections of the errata (``tests/test_physical.py`` derives each):

* ``compliance(h, mu) = h^3 / (3 mu)`` and ``flow(h, k) = h k``: a layer's normal response (``EqForW``);
* ``stiffness(c1, c2) = 1 / (c1 + c2)``: ``m`` of two layers pressed by the same pressure;
* ``creep_rate(m, f1, f2) = m (f1 + f2)``: the derived chi (the printed one is a sum of the layers' own rates);
* ``tangential(h, mu) = h^2 / (2 mu)``: ``u = -tangential grad P`` (``EqForU``);
* ``gap_coefficient(R_a, R_b) = 1/(2 R_a) + 1/(2 R_b)``: A or B of ``Phi_Eq`` from the two bones' radii;
* ``tangential_coefficient(t1, R1, t2, R2) = t1/(2 R1) + t2/(2 R2)``: A~ or B~ of ``TildePhi_Eq``;
* ``consistent_weight(t1, c1, t2, c2) = (t1 c1 + t2 c2) / (c1 + c2)``: ell_bar of the consistent kinematics
  (the book's symbol; the arguments t_n are the layers' ell_n = h_n^2 / 2 mu_n), the tangential weights averaged
  with each layer's share c_n / (c1 + c2) of the normal displacement
  (``symbolic.formulation.consistent_gap``);
* the zero-order closed form in a joint's terms (Section 4.1): ``beta0`` (``beta_0_sol``, rationalised),
  ``kappa`` (K F = kappa b0^6, from ``load`` and ``ee_2_0``), ``approach_factor`` (delta0 / b0^2, ``delta_0``)
  and ``peak_factor`` (eta0 / (mu b0^4), ``ee_2_0``).
"""

from __future__ import annotations

import math

__all__ = ["compliance", "flow", "stiffness", "creep_rate", "tangential", "gap_coefficient", "tangential_coefficient",
           "consistent_weight", "beta0", "kappa", "approach_factor", "peak_factor"]


def compliance(h, mu):
    """h^3 / (3 mu_s): a layer's instantaneous normal response to Delta P (``EqForW``; 0 for a rigid layer)."""
    return h**3 / (3 * mu)


def flow(h, k):
    """h k: a layer's creep response to int Delta P (``EqForW`` in physical time)."""
    return h * k


def stiffness(c1, c2):
    """``m`` = 1 / (c1 + c2) of two layers with compliances c1, c2 (``m``)."""
    return 1 / (c1 + c2)


def creep_rate(m, f1, f2):
    """chi = m (f1 + f2), the compliance-weighted mean of the layers' rates 3 mu_n k_n / h_n^2 (errata)."""
    return m * (f1 + f2)


def tangential(h, mu):
    """h^2 / (2 mu_s): u = -(h^2 / (2 mu_s)) grad P (``EqForU``)."""
    return h**2 / (2 * mu)


def gap_coefficient(R_a, R_b):
    """1/(2 R_a) + 1/(2 R_b): the gap's coefficient along one direction from the radii of the two bones there."""
    return 1 / (2 * R_a) + 1 / (2 * R_b)


def tangential_coefficient(t1, R1, t2, R2):
    """t1/(2 R1) + t2/(2 R2), with t_n = :func:`tangential` of layer n and R_n its bone's radius (A~ or B~)."""
    return t1 / (2 * R1) + t2 / (2 * R2)


def consistent_weight(t1, c1, t2, c2):
    """ell_bar = (t1 c1 + t2 c2) / (c1 + c2): the weight of -sum u_n . grad w_n in the gap, with u_n = -t_n grad P
    (t_n: the book's ell_n = h_n^2 / 2 mu_n, ``EqForU``) and w_n the share c_n / (c1 + c2) of the layers' normal
    displacement (their compliances c_n)."""
    return (t1 * c1 + t2 * c2) / (c1 + c2)


def beta0(e1, sqrt=math.sqrt):
    """The zero-order axis ratio, ``beta_0_sol`` rationalised: e1 sqrt(6 / ((1 - e1^2) + sqrt(e1^4 + 34 e1^2 + 1))).

    The printed ((e1^2 - 1) + sqrt(D)) / 6 equals 6 e1^2 / ((1 - e1^2) + sqrt(D)), which has no cancellation for small
    e1 (the printed form loses every digit below e1 ~ 1e-8)."""
    e1sq = e1 * e1
    return e1 * sqrt(6 / ((1 - e1sq) + sqrt(e1sq * e1sq + 34 * e1sq + 1)))


def kappa(mu, beta, pi=math.pi):
    """K F = kappa b0^6 with kappa = mu pi / (12 beta0 (3 + beta0^2)): the zero-order force-size law."""
    return mu * pi / (12 * beta * (3 + beta * beta))


def approach_factor(beta):
    """delta0 / b0^2 = (1 + beta0^2) / (3 + beta0^2) (``delta_0``)."""
    return (1 + beta * beta) / (3 + beta * beta)


def peak_factor(beta):
    """eta0 / (mu b0^4) = 1 / (4 (3 + beta0^2)) (``ee_2_0``): the centre's p = K P, and P itself at t = 0."""
    return 1 / (4 * (3 + beta * beta))
