"""Symbolic derivations (sympy) of the paper's coefficient equations.

The computer, not the reader, substitutes the ansatz into the governing
equation and collects powers of x1, x2. The numeric modules are checked
against what these functions derive (``tests/test_symbolic.py``).
"""

from __future__ import annotations

import sympy as sp

__all__ = ["symbols", "zero_order_coefficients", "zero_order_solution", "zero_order_force"]


def symbols():
    """The sympy symbols used here, all positive: x1, x2, b, beta, eta, delta, mu, e1."""
    return sp.symbols("x1 x2 b beta eta delta mu e1", positive=True)


def zero_order_coefficients():
    """Coefficients of 1, x1^2, x2^2 in ``G_0 = Delta p - mu (Psi_1 - delta)`` (``G_0``, ``G_0a``).

    The ansatz is ``repr_0_1``: ``p = eta (1 - x1^2/b^2 - beta^2 x2^2/b^2)^2``. Returns a dict
    ``{1: q0, x1**2: q1, x2**2: q2}`` of expressions that must vanish
    (compare ``p_0_equ1``..``p_0_equ3``, where q0 is printed divided by -mu).
    """
    x1, x2, b, beta, eta, delta, mu, e1 = symbols()
    p = eta * (1 - x1**2 / b**2 - beta**2 * x2**2 / b**2) ** 2
    G0 = sp.expand(sp.diff(p, x1, 2) + sp.diff(p, x2, 2) - mu * (x1**2 + e1**2 * x2**2 - delta))
    poly = sp.Poly(G0, x1, x2)
    coefficients = {sp.Integer(1): poly.coeff_monomial(1), x1**2: poly.coeff_monomial(x1**2),
                    x2**2: poly.coeff_monomial(x2**2)}
    leftover = sp.expand(G0 - sum(c * m for m, c in coefficients.items()))
    if leftover != 0:
        raise AssertionError(f"G_0 has monomials beyond 1, x1^2, x2^2: {leftover}")
    return coefficients


def zero_order_solution():
    """Solve the three coefficient equations for eta, delta and beta^2 (``beta_0``, ``ee_2_0``, ``delta_0``).

    Returns a dict with ``beta0_squared``, ``eta0`` and ``delta0`` as expressions in b, mu, e1,
    and ``biquadratic``, the polynomial in beta whose positive root is beta0.
    """
    x1, x2, b, beta, eta, delta, mu, e1 = symbols()
    q = zero_order_coefficients()
    eta_sol = sp.solve(q[x1**2], eta)[0]
    # eliminate eta between the x1^2 and x2^2 equations: a biquadratic in beta
    numerator = sp.factor(sp.numer(sp.together(q[x2**2].subs(eta, eta_sol))))
    biquadratic = sp.expand(sp.Mul(*[f for f in sp.Mul.make_args(numerator) if f.has(beta)]))
    if sp.Poly(biquadratic, beta).LC().could_extract_minus_sign():
        biquadratic = -biquadratic
    B = sp.Symbol("B", positive=True)  # B = beta^2
    roots = sp.solve(sp.expand(biquadratic).subs(beta, sp.sqrt(B)), B)
    positive = [r for r in roots if sp.N(r.subs(e1, sp.Rational(1, 2))) > 0]
    if len(positive) != 1:
        raise AssertionError(f"expected one positive root for beta^2, got {roots}")
    delta_sol = sp.solve(q[sp.Integer(1)].subs(eta, eta_sol), delta)[0]
    return {
        "biquadratic": biquadratic,
        "beta0_squared": sp.simplify(positive[0]),
        "eta0": sp.simplify(eta_sol),
        "delta0": sp.simplify(delta_sol),
    }


def zero_order_force():
    """``iint p dx`` over the ellipse for the ansatz ``repr_0_1``: equals K F by ``load``.

    Uses ``x1 = b r cos(theta)``, ``x2 = (b/beta) r sin(theta)``, Jacobian ``b^2 r / beta``.
    """
    x1, x2, b, beta, eta, delta, mu, e1 = symbols()
    r, theta = sp.symbols("r theta", nonnegative=True)
    integrand = eta * (1 - r**2) ** 2 * b**2 * r / beta
    return sp.simplify(sp.integrate(sp.integrate(integrand, (r, 0, 1)), (theta, 0, 2 * sp.pi)))
