"""The first-order system (varepsilon_1_00 .. _04) derived by sympy, against a hand derivation and the print."""

import pytest
import sympy as sp

from cartilage import symbolic

S = symbolic.first_order_symbols()
eta, delta, b, beta, mu, e1, e2, eps = (S[k] for k in ("eta", "delta", "b", "beta", "mu", "e1", "e2", "eps"))
a40, a22, a04 = S["a40"], S["a22"], S["a04"]
th = {k: S[f"theta{k}"] for k in ("20", "22", "40", "42", "44")}

# By hand from p_1_2, p_0_2 and nabla_0: Delta p0 + eps Delta p1 - mu (Psi_1 - delta - eps grad Psi_2 . grad P0)
HAND = {
    "1": -4 * eta * (1 + beta**2) / b**2 + mu * delta,
    "x1^2": 4 * eta * ((3 + beta**2) / b**4 + eps * (6 * a40 + a22)) - mu * (1 + 8 * eps * th["20"]),
    "x2^2": 4 * eta * (beta**2 * (1 + 3 * beta**2) / b**4 + eps * (a22 + 6 * a04))
    - mu * (e1**2 + 8 * eps * e2**2 * th["22"]),
    "x1^4": -eps * 4 * eta / b**2 * (a40 * (15 + beta**2) + a22) + 8 * eps * mu * th["40"],
    "x1^2 x2^2": -eps * 24 * eta / b**2 * (a40 * beta**2 + a22 * (1 + beta**2) + a04)
    + 8 * eps * mu * (1 + e2**2) * th["42"],
    "x2^4": -eps * 4 * eta / b**2 * (a04 * (15 * beta**2 + 1) + a22 * beta**2) + 8 * eps * mu * e2**2 * th["44"],
}


@pytest.mark.parametrize("monomial", symbolic.MONOMIALS)
def test_derived_system_matches_the_hand_derivation(monomial):
    assert sp.simplify(symbolic.first_order_system()[monomial] - HAND[monomial]) == 0


def test_printed_system_differs_in_the_sign_of_every_eps_theta_term():
    """Erratum: varepsilon_1_20 .. varepsilon_1_04 print -eps theta where the derivation gives +eps theta."""
    diff = symbolic.first_order_differences()
    assert diff["1"] == 0  # varepsilon_1_00 is right
    expected = {"x1^2": -16 * eps * mu * th["20"], "x2^2": -16 * eps * mu * e2**2 * th["22"],
                "x1^4": 16 * eps * mu * th["40"], "x1^2 x2^2": 16 * eps * mu * (1 + e2**2) * th["42"],
                "x2^4": 16 * eps * mu * e2**2 * th["44"]}
    for monomial, value in expected.items():
        assert sp.simplify(diff[monomial] - value) == 0, monomial


def test_p_1_2_and_p_0_2_the_printed_laplacians_are_right():
    x1, x2 = sp.symbols("x1 x2", real=True)
    Q0 = 1 - x1**2 / b**2 - beta**2 * x2**2 / b**2
    Q1 = a40 * x1**4 + a22 * x1**2 * x2**2 + a04 * x2**4
    lap = lambda f: sp.diff(f, x1, 2) + sp.diff(f, x2, 2)  # noqa: E731
    p_0_2 = eta * (-4 / b**2 * (1 + beta**2) + x1**2 * 4 / b**4 * (3 + beta**2)
                   + x2**2 * 4 * beta**2 / b**4 * (1 + 3 * beta**2))
    p_1_2 = 2 * eta * ((12 * a40 + 2 * a22) * x1**2 + (2 * a22 + 12 * a04) * x2**2
                       - (12 * beta**2 * a40 + 12 * a22 * (1 + beta**2) + 12 * a04) / b**2 * x1**2 * x2**2
                       - (a40 * (30 + 2 * beta**2) + 2 * a22) / b**2 * x1**4
                       - (2 * a22 * beta**2 + a04 * (2 + 30 * beta**2)) / b**2 * x2**4)
    assert sp.expand(lap(eta * Q0**2) - p_0_2) == 0
    assert sp.expand(lap(2 * eta * Q0 * Q1) - p_1_2) == 0


def test_scaled_solution_reduces_to_zero_order_at_eps_0():
    r = symbolic.first_order_scaled()
    s = r["symbols"]
    beta0_sq = symbolic.zero_order_solution()["beta0_squared"].subs(symbolic.symbols()[7], s["e1"])
    assert sp.simplify(r["beta_squared"].subs(s["eps"], 0) - beta0_sq) == 0
    assert sp.simplify(r["eta_hat"].subs(s["eps"], 0) - s["mu"] / (4 * (3 + s["beta"] ** 2))) == 0


def test_varepsilon_1_cannot_close_the_system_at_eps_0():
    """At eps = 0, varepsilon_1 holds for every b once beta = beta0: it does not impose the load (Remark 2)."""
    r = symbolic.first_order_scaled()
    s = r["symbols"]
    B, e1s, mus = s["B"], s["e1"], s["mu"]
    beta_sq = r["beta_squared"].subs(s["eps"], 0)
    eta_hat = r["eta_hat"].subs(s["eps"], 0).subs(s["beta"], sp.sqrt(beta_sq))
    delta = r["delta"].subs(s["eta_hat"], eta_hat).subs(s["beta"], sp.sqrt(beta_sq))
    # A_10 / A_00 over the ellipse (A_00): B (beta^2 + e1^2) / (4 beta^2)
    ratio = B * (beta_sq + e1s**2) / (4 * beta_sq)
    residual = sp.simplify(delta - ratio)
    assert residual == 0
    assert sp.diff(delta - ratio, B) .subs({e1s: sp.Rational(1, 2), mus: 2}).simplify() == 0
