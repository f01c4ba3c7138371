"""The derivations a reader follows in the chapters agree with the library's.

Each chapter shows its main derivation as short sympy cells tagged ``derivation``; the library keeps the same
derivation as functions (``cartilage.symbolic``), which the solvers and the other tests use. Here the tagged cells
of each chapter are run on their own, in order, in a fresh namespace (sympy, and the library's typesetting only;
the display calls made silent), and what they leave behind is compared with the library's result: symbolically,
to zero, so that a change on either side that alters a formula fails.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sympy as sp

from cartilage import symbolic

BOOK = Path(__file__).resolve().parent.parent / "book"


def run_derivation(chapter: str) -> dict:
    """Run the ``derivation`` cells of ``book/<chapter>.ipynb`` and return their namespace."""
    notebook = json.loads((BOOK / f"{chapter}.ipynb").read_text(encoding="utf-8"))
    cells = [c for c in notebook["cells"] if c["cell_type"] == "code" and "derivation" in c["metadata"].get("tags", [])]
    assert cells, f"{chapter} has no derivation cells"
    from cartilage.site import paper

    # sympy, and the typesetting the cells end with; nothing of the library's derivations
    namespace = {"sp": sp, "display": lambda *a, **k: None, "Math": lambda text: text, "symbolic": symbolic,
                 "paper": paper}
    for cell in cells:
        exec(compile("".join(cell["source"]), f"{chapter}.ipynb", "exec"), namespace)  # noqa: S102
    return namespace


def zero(expr) -> bool:
    return sp.simplify(sp.expand(expr)) == 0


@pytest.fixture(scope="module")
def zero_order():
    return run_derivation("zero-order")


def test_zero_order_coefficients_are_the_librarys(zero_order):
    library = symbolic.zero_order_coefficients()
    assert set(library) == set(zero_order["q"])
    for monomial, coefficient in library.items():
        assert zero(zero_order["q"][monomial] - coefficient), monomial


def test_zero_order_solution_is_the_librarys(zero_order):
    library = symbolic.zero_order_solution()
    assert zero(zero_order["biquadratic"] - library["biquadratic"])
    for name in ("beta0_squared", "eta0", "delta0"):
        assert zero(zero_order[name] - library[name]), name
    assert zero(zero_order["force"] - symbolic.zero_order_force())


def test_zero_order_root_is_the_printed_beta_0_sol(zero_order):
    """Independent of both: the printed biquadratic beta_0, 3 beta^4 + (1 - e1^2) beta^2 - 3 e1^2 = 0."""
    beta, e1 = zero_order["beta"], zero_order["e1"]
    printed = 3 * beta**4 + (1 - e1**2) * beta**2 - 3 * e1**2
    assert zero(sp.expand(zero_order["biquadratic"]) - printed)
    assert zero(printed.subs(beta, sp.sqrt(zero_order["beta0_squared"])))


@pytest.fixture(scope="module")
def first_order():
    return run_derivation("first-order")


def test_first_order_system_is_the_librarys(first_order):
    library = symbolic.first_order_system()
    assert set(library) == set(first_order["system"])
    for name, equation in library.items():
        assert zero(first_order["system"][name] - equation), name


def test_first_order_memory_terms_follow_nabla_0(first_order):
    """Independent of the library: the x1^2 coefficient of the gradient term under K^{-1} is -8 theta_20 (the
    chapter's check by hand of the sign of varepsilon_1_20)."""
    x1, x2 = first_order["x1"], first_order["x2"]
    Theta = sp.Poly(first_order["Theta"], x1, x2)
    assert zero(Theta.coeff_monomial(x1**2) + 8 * first_order["theta"][2, 0])


def test_first_order_step_weights_are_volterras(first_order):
    """The weights sympy integrates in the chapter against the library's recurrence, at chi h small and large."""
    import numpy as np

    from cartilage import volterra

    chi, h = first_order["chi"], first_order["h"]
    weights = [sp.lambdify((chi, h), first_order[name]) for name in ("decay", "w0", "w1")]
    for c, step in ((0.7, 0.3), (1.0, 0.05), (20.0, 0.5)):
        library = volterra.K_inv_weights(np.array([0.0, step]), c)
        # the library's small-z series is used below chi h = 1e-3 only; elsewhere both are the closed form
        np.testing.assert_allclose([w(c, step) for w in weights], [w[0] for w in library], rtol=1e-12)


def test_thin_layer_displacements_are_the_librarys():
    chapter = run_derivation("formulation")
    library = symbolic.thin_layer_displacements()
    for n in range(2):
        assert zero(chapter["u_profile"][n] - library["u_profile"][n])
    assert zero(chapter["w_top"] - library["w_top"])


def test_thin_layer_displacements_are_EqForW_physical():
    """Independent of the library: u(h) = -h^2/(2 mu_s) grad P and w(h) = h^3/(3 mu_s) Delta P + k h Delta I, the
    relations (eq-EqForW-physical) the chapter states in SI units."""
    chapter = run_derivation("formulation")
    x1, x2, zeta, h, mu_s, k = (chapter[n] for n in ("x1", "x2", "zeta", "h", "mu_s", "k"))
    P, I = chapter["P"], chapter["I"]
    assert zero(chapter["u_profile"][0].subs(zeta, h) + h**2 / (2 * mu_s) * sp.diff(P, x1))
    laplacian = lambda f: sp.diff(f, x1, 2) + sp.diff(f, x2, 2)  # noqa: E731
    assert zero(chapter["w_top"] - h**3 / (3 * mu_s) * laplacian(P) - k * h * laplacian(I))


def test_moment_hierarchy_is_the_librarys():
    chapter = run_derivation("identities")
    derived, printed_2N = symbolic.hierarchy(3)
    from_printed, _ = symbolic.hierarchy(3, printed=True)
    assert zero(chapter["derived"] - derived) and zero(chapter["printed_2N"] - printed_2N)
    assert zero(chapter["from_printed_psi_j"] - from_printed)
    # the erratum on Psi_j, independent of the library: the printed Psi_2N follows from the corrected recursion only
    assert zero(chapter["derived"] - chapter["printed_2N"])
    assert not zero(chapter["from_printed_psi_j"] - chapter["printed_2N"])
