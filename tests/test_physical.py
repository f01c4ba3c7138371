"""Section 2 in SI units (cartilage.physical, symbolic.thin_layer_displacements, symbolic.gap_kinematics).

Independent checks: the thin-layer relations against the exact Fourier-Laplace solution of a biphasic layer
(mpmath, written out here); every dimensionless group by sympy.physics.units; the special case of the paper
as the general formula with one rigid flat layer; the axisymmetric limit; the presets' published inputs.
"""

import math
import re

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from sympy.physics import units as U

from cartilage import StepLoad, physical, symbolic, zero_order
from cartilage.physical import Joint, Layer
from cartilage.studies import presets

FEMUR = Layer(thickness=2.4e-3, shear_modulus=0.45e6, permeability=1.6e-15)
TIBIA = Layer(thickness=1.5e-3, shear_modulus=0.7e6, permeability=1.1e-15)
JOINT = Joint(layers=(FEMUR, TIBIA), radii=((0.035, 0.09), (0.2, -0.3)))


# --------------------------------------------------------------------------- exact biphasic layer (independent)

def biphasic_mode(xi, s, h, mu, lam, k):
    """Top-surface displacements (u, w) of a linear biphasic layer 0 < z < h for the pressure mode exp(i xi x)
    in the Laplace variable s: bonded, impermeable base; frictionless, impermeable top loaded by P = 1.

    Plane strain (a 3-D mode of an isotropic layer reduces to it). Y = (u, u', w, w', p, p') obeys Y' = M Y:
    mu Lap u + (lam + mu) grad div u = grad p (solid + fluid equilibrium), s div u = k Lap p (volume balance).
    """
    mp.mp.dps = 50
    xi, s, h, mu, lam, k = map(mp.mpf, (xi, s, h, mu, lam, k))
    i, H = mp.mpc(0, 1), lam + 2 * mu
    M = mp.zeros(6, 6)
    M[0, 1] = M[2, 3] = M[4, 5] = 1
    M[1, 0], M[1, 3], M[1, 4] = xi**2 * (lam + 2 * mu) / mu, -(lam + mu) / mu * i * xi, i * xi / mu
    M[3, 2], M[3, 1], M[3, 5] = mu * xi**2 / H, -(lam + mu) * i * xi / H, 1 / H
    M[5, 4], M[5, 0], M[5, 3] = xi**2, s / k * i * xi, s / k
    E = mp.expm(M * h)
    rows = [[0, mu, i * xi * mu, 0, 0, 0],  # shear traction
            [lam * i * xi, 0, 0, H, -1, 0],  # normal total stress
            [0, 0, 0, 0, 0, 1]]  # no flux through the top
    A = mp.matrix(3, 3)
    for r, row in enumerate(rows):
        for c, col in enumerate((1, 3, 4)):  # unknown at z = 0: u', w', p (u = w = p' = 0 there)
            A[r, c] = sum(row[q] * E[q, col] for q in range(6))
    a = mp.lu_solve(A, mp.matrix([0, -1, 0]))
    top = E * mp.matrix([0, a[0], 0, a[1], a[2], 0])
    return top[0], top[2]


@pytest.mark.parametrize("s", [1e4, 3.0, 0.3], ids=["elastic instant", "creep", "late"])
def test_EqForW_EqForU_against_the_exact_biphasic_layer(s):
    """For P = exp(i xi x): thin layer w = -xi^2 (h^3/(3 mu) + h k / s), u = -(h^2/(2 mu)) i xi (Laplace domain).

    At xi h = 0.003 the exact solution differs by O((xi h)^2) and, late, by the lateral drainage the thin layer
    neglects, O(H_A k xi^2 / s): measured 1.6e-5, 2.7e-5, 1.1e-4 (w and u alike); bound 2e-3. lambda_s does
    not enter the thin-layer relations (the exact one depends on it at those orders).
    """
    h, mu, lam, k, xi = 1.0, 1.0, 1.5, 1.0, 0.003
    u, w = biphasic_mode(xi, s, h, mu, lam, k)
    layer = Layer(thickness=h, shear_modulus=mu, permeability=k)
    w_thin = -xi**2 * (layer.compliance + layer.flow / s)
    u_thin = -layer.tangential * 1j * xi
    assert complex(w / w_thin) == pytest.approx(1.0, abs=2e-3)
    assert complex(u / u_thin) == pytest.approx(1.0, abs=2e-3)


def test_two_layers_chi_is_m_times_the_sum_of_h_k_not_the_printed_sum():
    """Erratum chi: two layers add their normal displacements, w1 + w2 = (1/m)[Delta P + chi int Delta P] with
    chi = m (h1 k1 + h2 k2), the compliance-weighted mean of 3 mu_n k_n / h_n^2. The paper prints the plain sum.
    Checked on the exact layers (each from biphasic_mode) at the creep time scale s = chi."""
    layers = [Layer(thickness=1.0, shear_modulus=1.0, permeability=1.0), Layer(thickness=0.6, shear_modulus=2.5,
                                                                              permeability=4.0)]
    joint = Joint(layers=tuple(layers), radii=((1.0, 2.0), (3.0, 4.0)))
    xi, s = 0.003, joint.chi
    exact = sum(complex(biphasic_mode(xi, s, L.thickness, L.shear_modulus, 1.0, L.permeability)[1]) for L in layers)
    derived = -xi**2 / joint.m * (1 + joint.chi / s)
    printed = -xi**2 / joint.m * (1 + joint.chi_printed / s)
    assert exact / derived == pytest.approx(1.0, abs=2e-3)  # measured 2.0e-5
    assert abs(exact / printed - 1) > 0.2  # measured 0.80
    identical = Joint(layers=(layers[0], layers[0]), radii=((1.0, 1.0), (1.0, 1.0)))
    assert identical.chi_printed / identical.chi == pytest.approx(2.0, rel=1e-14)


def test_thin_layer_derivation_by_sympy():
    """symbolic.thin_layer_displacements: the Poiseuille-like profile, EqForU at the top, EqForW's two terms."""
    r = symbolic.thin_layer_displacements()
    s = r["symbols"]
    x1, zeta, h, mu_s, k, P, I = (s[n] for n in ("x1", "zeta", "h", "mu_s", "k", "P", "I"))
    assert sp.simplify(r["u_profile"][0] + zeta * (2 * h - zeta) / (2 * mu_s) * sp.diff(P, x1)) == 0
    assert sp.simplify(r["u_top"][0] + h**2 / (2 * mu_s) * sp.diff(P, x1)) == 0  # EqForU, physical variables
    lap = lambda f: sp.diff(f, s["x1"], 2) + sp.diff(f, s["x2"], 2)  # noqa: E731
    assert sp.simplify(r["w_top"] - (h**3 / (3 * mu_s) * lap(P) + h * k * lap(I))) == 0  # EqForW, physical


def test_gap_kinematics_sign_and_the_tangent_reading():
    """Erratum EqForPhi: the point above x came from x - u, so the height is -Phi(x) + u Phi' + w, not the
    printed -Phi(x) - u Phi' + w; for u along the curved surface the u term cancels."""
    g = symbolic.gap_kinematics()
    s = g["symbols"]
    x, Phi, u, w = s["x"], s["Phi"], s["u"], s["w"]
    slope = sp.diff(Phi, x)
    assert sp.simplify(g["first"]["printed"] - (w - u * slope)) == 0
    assert sp.simplify(g["first"]["horizontal"] - (w + u * slope)) == 0
    assert sp.simplify(g["first"]["tangent"] - w * sp.sqrt(1 + slope**2)) == 0
    # what linear theory drops contains -u w', of the kept term's size wherever w' ~ Phi' (in contact)
    assert sp.simplify(g["second_horizontal"] + u * (u * sp.diff(Phi, x, 2) / 2 + slope * sp.diff(u, x)
                                                     + sp.diff(w, x))) == 0


# --------------------------------------------------------------------------- units

h1, h2, mu1, mu2, k1, k2, R11, R12, R21, R22, F = sp.symbols("h1 h2 mu1 mu2 k1 k2 R11 R12 R21 R22 F", positive=True)
_UNITS = {h1: U.meter, h2: U.meter, mu1: U.pascal, mu2: U.pascal, k1: U.meter**4 / (U.newton * U.second),
          k2: U.meter**4 / (U.newton * U.second), R11: U.meter, R12: U.meter, R21: U.meter, R22: U.meter,
          F: U.newton}


def test_units_of_every_group():
    """m [Pa/m^3], chi [1/s], mu [Pa/m^4], eps [m^2/Pa] (so EqFP_new is not dimensionless), and e1, e2, eps_hat,
    chi t and the strain dimensionless, by sympy.physics.units."""
    m = 1 / (h1**3 / (3 * mu1) + h2**3 / (3 * mu2))
    chi = m * (h1 * k1 + h2 * k2)
    A = 1 / (2 * R11) + 1 / (2 * R12)
    B = 1 / (2 * R21) + 1 / (2 * R22)
    At = h1**2 / (4 * mu1 * R11) + h2**2 / (4 * mu2 * R12)
    Bt = h1**2 / (4 * mu1 * R21) + h2**2 / (4 * mu2 * R22)
    mu, eps = A * m, At / A
    expected = {
        m: U.pascal / U.meter**3, chi: 1 / U.second, mu: U.pascal / U.meter**4, eps: U.meter**2 / U.pascal,
        sp.sqrt(B / A): 1, sp.sqrt(Bt / At): 1, eps * mu ** sp.Rational(2, 3) * F ** sp.Rational(1, 3): 1,
        mu * eps: 1 / U.meter**2,  # the paper's "mu eps << chi" compares 1/m^2 with 1/s
        (F / mu) ** sp.Rational(1, 6): U.meter,
    }
    for expr, unit in expected.items():
        ratio = sp.simplify(U.util.convert_to(expr.subs(_UNITS) / unit, [U.meter, U.kilogram, U.second]))
        assert ratio.free_symbols <= {h1, h2, mu1, mu2, k1, k2, R11, R12, R21, R22, F}, (expr, ratio)
        assert not ratio.atoms(U.Quantity), (expr, ratio)


def test_scaled_model_reproduces_the_physical_closed_form():
    """The zero-order solution through joint.model and the scales against the closed form in SI units:
    b0^6 = 12 beta0 (3 + beta0^2) F / (pi A m), delta_* = A (1 + beta0^2)/(3 + beta0^2) b0^2,
    P(0) = mu b0^4 / (4 (3 + beta0^2))."""
    res = physical.solve(JOINT, StepLoad(600.0), [0.0], order=0)
    beta = float(zero_order.beta0(JOINT.e1))
    b0 = (12 * beta * (3 + beta**2) * 600.0 / (math.pi * JOINT.A * JOINT.m)) ** (1 / 6)
    # measured within 1.6e-15 relative: the same formulas through two scalings
    assert res.semi_axes[0, 0] == pytest.approx(b0, rel=1e-13)
    assert res.semi_axes[0, 1] == pytest.approx(b0 / beta, rel=1e-13)
    assert res.approach[0] == pytest.approx(JOINT.A * (1 + beta**2) / (3 + beta**2) * b0**2, rel=1e-13)
    assert res.peak_pressure[0] == pytest.approx(JOINT.mu * b0**4 / (4 * (3 + beta**2)), rel=1e-13)
    assert res.area[0] == pytest.approx(math.pi * b0**2 / beta, rel=1e-13)


def test_creep_in_seconds():
    """Under a held load b0^6 grows like 1 + chi t with chi in 1/s (b_0(t) with K F = F (1 + chi t))."""
    res = physical.solve(JOINT, StepLoad(600.0), [0.0, 100.0, 1000.0], order=0)
    ratio = (res.semi_axes[:, 0] / res.semi_axes[0, 0]) ** 6
    np.testing.assert_allclose(ratio, 1 + JOINT.chi * res.t, rtol=1e-13)  # measured 1.1e-15


# --------------------------------------------------------------------------- special cases

def test_special_case_is_one_rigid_flat_layer():
    """m_inf, chi_inf and the corrected EqForPress_inf1: one cartilage layer (2) against a rigid flat (1).

    The paper's mu_{s,2} = inf must read mu_{s,1} = inf (errata); then m = 3 mu2 / h2^3, chi = 3 mu2 k2 / h2^2,
    Phi = Phi^(2), and the tangential term m grad Phi~ . grad P = (3/(2 h2)) (x1/R1 dP/dx1 + x2/R2 dP/dx2).
    """
    R1, R2 = 0.03, 0.05
    joint = Joint(layers=(Layer.rigid(), TIBIA), radii=((math.inf, math.inf), (R1, R2)))
    mu2, h2, k2 = TIBIA.shear_modulus, TIBIA.thickness, TIBIA.permeability
    assert joint.m == pytest.approx(3 * mu2 / h2**3, rel=1e-14)
    assert joint.chi == pytest.approx(3 * mu2 * k2 / h2**2, rel=1e-14)
    assert (joint.A, joint.B) == pytest.approx((1 / (2 * R1), 1 / (2 * R2)), rel=1e-14)
    At, Bt = joint.tangential_coefficients
    assert joint.m * 2 * At == pytest.approx(3 / (2 * h2 * R1), rel=1e-14)  # coefficient of x1 dP/dx1
    assert joint.m * 2 * Bt == pytest.approx(3 / (2 * h2 * R2), rel=1e-14)  # of x2 dP/dx2 (printed: dP/dx1)
    assert joint.chi_printed == pytest.approx(joint.chi, rel=1e-14)  # the printed chi is right for one layer
    # the strain is the cartilage's own: the rigid flat's nominal thickness does not count
    res = physical.solve(joint, StepLoad(300.0), [0.0], order=0)
    assert res.strain[0] == pytest.approx(res.approach[0] / h2, rel=1e-14)


def test_axisymmetric_limit_is_a_circle_with_the_footnote_form():
    """e1 = 1: the zone is a circle, beta0 = 1, delta0 = b0^2 / 2 (Exercise 2 of the zero-order chapter), and
    EqFP_new reads K[(1/r)(r P')'] = mu (r^2 - delta - 2 eps r P') in polar form (e2 = 1)."""
    layer = Layer(thickness=2e-3, shear_modulus=0.5e6, permeability=1e-15)
    joint = Joint(layers=(layer, layer), radii=((0.04, 0.04), (0.06, 0.06)))
    assert joint.e1 == 1.0 and joint.e2 == pytest.approx(1.0, rel=1e-15)
    res = physical.solve(joint, StepLoad(500.0), [0.0], order=0)
    assert res.semi_axes[0, 0] == pytest.approx(res.semi_axes[0, 1], rel=1e-14)
    assert res.approach[0] == pytest.approx(joint.A * res.semi_axes[0, 0] ** 2 / 2, rel=1e-13)
    r, eps, mu, delta = sp.symbols("r epsilon mu delta", positive=True)
    P = sp.Function("P")(r)
    x1, x2 = sp.symbols("x1 x2", real=True)
    Pc = sp.Function("P")(sp.sqrt(x1**2 + x2**2))
    cartesian = 2 * x1 * sp.diff(Pc, x1) + 2 * x2 * sp.diff(Pc, x2)  # grad Psi_2 . grad P with e2 = 1
    polar = (2 * r * sp.diff(P, r)).subs(r, sp.sqrt(x1**2 + x2**2))
    assert sp.simplify(cartesian - polar.doit()) == 0


def test_swapped_axes_are_reported():
    joint = Joint(layers=(FEMUR, TIBIA), radii=((0.09, 0.035), (-0.3, 0.2)))
    assert joint.swapped and not JOINT.swapped
    assert (joint.A, joint.B, joint.e1) == pytest.approx((JOINT.A, JOINT.B, JOINT.e1), rel=1e-14)
    res = physical.solve(joint, StepLoad(600.0), [0.0], order=0)
    assert "second direction" in res.axes


def test_alternative_moduli_convert_to_the_shear_modulus():
    mu, nu = 0.3e6, 0.1
    H = 2 * mu * (1 - nu) / (1 - 2 * nu)
    lam, E = H - 2 * mu, 2 * mu * (1 + nu)
    for kwargs in [dict(aggregate_modulus=H, poisson_ratio=nu), dict(aggregate_modulus=H, lame_lambda=lam),
                   dict(youngs_modulus=E, poisson_ratio=nu), dict(lame_lambda=lam, poisson_ratio=nu)]:
        layer = Layer(thickness=2e-3, permeability=1e-15, **kwargs)
        assert layer.shear_modulus == pytest.approx(mu, rel=1e-12)
        assert layer.aggregate_modulus == pytest.approx(H, rel=1e-12)


def test_presets_reproduce_their_published_inputs():
    """The numbers the presets are built from (book/references.bib), read back from the objects."""
    knee = presets.PRESETS["knee, standing"][0]
    femur, tibia = knee.layers
    assert femur.thickness == pytest.approx(2.15e-3)  # ShepherdSeedhom1999
    assert tibia.thickness == pytest.approx(2.25e-3)  # Seidenstuecker2019
    assert femur.aggregate_modulus == pytest.approx(0.59e6) and femur.poisson_ratio == pytest.approx(0.13)  # Athanas.
    assert femur.permeability == pytest.approx(1.2e-15)
    assert knee.radii == ((0.039, 0.020), (math.inf, -0.022))  # FARO: 30^2/23 mm sagittal; 20, -22 mm frontal
    oa_tibia = presets.PRESETS["OA knee, standing"][0].layers[1]
    assert oa_tibia.thickness == pytest.approx(2.00e-3, rel=1e-12)  # Seidenstuecker2019: 2.00 mm in medial OA
    assert presets.PRESETS["knee, standing"][1].F0 == pytest.approx(0.7 * 1.07 * 750, rel=0.01)  # Kutzner2010
    assert presets.PRESETS["knee, walking"][1](1.0) == pytest.approx(0.7 * 2.61 * 750, rel=0.01)
    assert presets.PRESETS["hip, walking"][1](1.0) == pytest.approx(2.38 * 750, rel=0.01)  # Bergmann2001
    assert presets.PRESETS["ankle, walking"][1](1.0) == pytest.approx(3.9 * 750, rel=0.01)  # Procter & Paul 1982
    hip = presets.PRESETS["hip, standing"][0]
    assert hip.radii[0][0] == pytest.approx(0.024) and hip.radii[1][0] == pytest.approx(-0.0245)  # Jamali2013
    for name, (joint, _, description, keys) in presets.PRESETS.items():
        assert isinstance(joint, Joint) and description and keys, name


def test_normal_displacement_is_negative_under_compression():
    """The text after pert_surfaces says w1, w2 are positive; with the sign convention that makes pert_surfaces,
    inequality and EqForW agree, the layers' normal displacement at the centre is w1 + w2 = (1/m) Delta P = -delta_*.
    Delta P by fourth-order differences of the zero-order pressure in SI units (h = 1e-3 of the semi-axis)."""
    res = physical.solve(JOINT, StepLoad(600.0), [0.0], order=0)
    sol, sc = res.solution, res.scales
    h = 1e-3 * sol.b[0]
    c = np.array([-1, 16, -30, 16, -1]) / (12 * h * h)
    offsets = np.arange(-2, 3) * h
    lap = sum(ci * (sol.pressure(o, 0.0)[0] + sol.pressure(0.0, o)[0]) for ci, o in zip(c, offsets, strict=True))
    lap_si = lap * sc.pressure / sc.length**2
    assert lap_si / JOINT.m == pytest.approx(-res.approach[0], rel=1e-7)  # measured 2e-10 (the differences' error)
    hip = presets.PRESETS["hip, standing"][0]
    assert hip.tangential_coefficients[0] < 0  # a concave bone makes A~ negative: not "positive numbers below one"


# --------------------------------------------------------------------------- where the model holds, said out loud

def _solve_quietly(joint, load, t, **kwargs):
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = physical.solve(joint, load, t, **kwargs)
    return res, [w for w in caught]


def test_each_limit_is_found_with_its_value_computed_independently():
    """A joint and load that exceed every limit of physical.LIMITS: each finding's value against the zero-order
    closed form in SI units (b0^6 = 12 beta0 (3 + beta0^2) K F / (pi A m), K F = F (1 + chi t)); the same
    findings are warned about, in words that name the quantity, its value and the limit."""
    layer = Layer(thickness=3e-3, shear_modulus=0.2e6, permeability=5e-15)
    joint = Joint(layers=(layer, layer), radii=((0.02, 0.03), (0.1, 0.2)))
    t = [0.0, 1e7]
    res, caught = _solve_quietly(joint, StepLoad(2000.0), t)
    beta = float(zero_order.beta0(joint.e1))
    b6 = 12 * beta * (3 + beta**2) * 2000.0 * (1 + joint.chi * np.array(t)) / (math.pi * joint.A * joint.m)
    b = b6 ** (1 / 6)
    strain = joint.A * (1 + beta**2) / (3 + beta**2) * b**2 / 6e-3
    zone = max(b[-1] / 0.02, b[-1] / beta / 0.03)  # the larger of (semi-axis / radius) over both directions
    thin = 3e-3 / b[0]  # the thicker layer over the smaller semi-axis, largest at t = 0
    drainage = t[-1] * (2 * 0.2e6) * 5e-15 / b[-1] ** 2  # H_A = 2 mu_s when only mu_s is known
    expected = {"strain": strain[-1], "zone_over_radius": zone, "thickness_over_zone": thin,
                "time_over_drainage": drainage}
    found = {f.name: f for f in res.validity}
    assert set(found) == set(expected)
    for name, value in expected.items():
        assert found[name].value == pytest.approx(value, rel=1e-12), name  # the same closed form: measured 1e-15
    assert found["thickness_over_zone"].t == 0.0 and found["strain"].t == t[-1]
    messages = [str(w.message) for w in caught if w.category is physical.ValidityWarning]
    assert len(messages) == 4
    # the limits as numbers (a substring "limit 0.1" would also pass "limit 0.15"): strain 10 %, the formulation
    # chapter's bound of the linear model; a zone of 0.45 bone radii; h/b 0.1; one lateral drainage time
    said = {name: float(re.search(r"beyond the model's limit ([0-9.eE+-]+):", m).group(1))
            for m in messages
            for name, words in (("strain", "mean strain"), ("zone_over_radius", "radius of curvature"),
                                ("thickness_over_zone", "h/b"), ("time_over_drainage", "drainage"))
            if words in m}
    assert said == {"strain": 0.10, "zone_over_radius": 0.45, "thickness_over_zone": 0.10, "time_over_drainage": 1.0}
    assert {name: f.limit for name, f in found.items()} == said
    assert any("lateral drainage time" in m for m in messages)


def test_a_joint_inside_every_limit_has_no_finding():
    """Thin layers on flat-ish bones under a small load: no finding, no warning."""
    layer = Layer(thickness=0.5e-3, shear_modulus=1e6, permeability=1e-15)
    joint = Joint(layers=(layer, layer), radii=((0.2, 0.3), (0.5, 0.9)))
    res, caught = _solve_quietly(joint, StepLoad(100.0), [0.0, 60.0])
    assert res.validity == () and not caught
    ratios = physical.ratios(joint, res.t, res.semi_axes, res.strain)
    assert all(np.all(v <= limit.limit) for v, limit in zip(ratios.values(), physical.LIMITS, strict=True))


@pytest.mark.parametrize("kwargs, quantity, hint", [
    (dict(thickness=2.4), "thickness = 2.4 m", "if it is in mm, give 0.0024 m"),
    (dict(thickness=2.4e-3, shear_modulus=0.4), "shear_modulus = 0.4 Pa", "if it is in MPa, give 4e+05 Pa"),
    (dict(thickness=2.4e-3, permeability=1.6e-3), "permeability = 0.0016 m^4/(N s)", "mm^4/(N s), give 1.6e-15"),
    (dict(thickness=2.4e-3, permeability=1.2), "permeability = 1.2 m^4/(N s)", "give 1.2e-15 m^4/(N s)"),
])
def test_unit_mistakes_warn_naming_the_quantity_and_its_unit(kwargs, quantity, hint):
    """The unit mistakes that users make: mm as m, MPa as Pa, mm^4/(N s) or 1e-15 left out of a permeability."""
    with pytest.warns(physical.UnitWarning) as caught:
        Layer(**({"shear_modulus": 0.4e6, "permeability": 1.2e-15} | kwargs))
    message = str(caught[0].message)
    assert quantity in message and hint in message


def test_a_force_far_from_any_joint_and_radii_in_mm_warn():
    with pytest.warns(physical.UnitWarning, match="force F = 560000 N"):
        _solve = physical.solve(JOINT, StepLoad(560e3), [0.0])
    with pytest.warns(physical.UnitWarning, match=r"R1\^\(1\) = 350 m .* if it is in mm, give 0.35 m"):
        Joint(layers=(FEMUR, TIBIA), radii=((350.0, 0.09), (0.2, -0.3)))
    assert _solve.validity  # and the strain it gives is said too


def test_a_permeability_without_its_exponent_is_reported_in_seconds_not_model_time():
    """chi t beyond 1e12: the message says the time in seconds, the joint's creep time and what to check."""
    with pytest.warns(physical.UnitWarning):
        soaked = Layer(thickness=2.4e-3, shear_modulus=0.45e6, permeability=1.6)
    joint = Joint(layers=(soaked, TIBIA), radii=JOINT.radii)
    with pytest.raises(ValueError, match=r"t = 600 s is beyond the model's reach .* check the permeabilities"):
        physical.solve(joint, StepLoad(600.0), [0.0, 600.0])


def test_first_order_failures_are_said_in_the_joints_terms():
    """A joint whose tangential term is too strong for the first order: the message gives eps_hat and the
    orders to use instead, not "reduce |eps|" (a physical user cannot set eps), and the time in seconds."""
    knee = presets.PRESETS["OA knee, walking"][0]
    with pytest.raises(physical.first_order.ValidityError) as info:
        _solve_quietly(knee, StepLoad(4000.0), [0.0], order=1, kinematics="horizontal")
    message = str(info.value)
    assert "reduce |eps|" not in message and "eps_hat" in message and "order='reference'" in message
