"""Section 2 by sympy: the thin-layer relations ``EqForW`` and ``EqForU`` derived for a biphasic layer, the
kinematics of the gap (``EqForPhi``: the printed sign against a horizontal and a tangential reading), and the
zero-order view of a joint in SI units as a sequence of definitions, which the physical explorer's JavaScript is
printed from (:func:`physical_zero_order`, with the formulas of :mod:`cartilage.relations`).
"""

from __future__ import annotations

import sympy as sp

from .. import relations

__all__ = ["thin_layer_displacements", "gap_kinematics", "physical_zero_order", "evaluate_steps",
           "tangential_first_order", "consistent_gap", "shear_thinning", "traction_first_order"]


def thin_layer_displacements():
    """The thin-layer relations ``EqForW``, ``EqForU`` in physical variables, derived (leading order in h/a).

    A biphasic layer 0 < zeta < h (zeta from the bone), bonded (u = 0) and impermeable at zeta = 0, loaded at
    zeta = h by the contact pressure P(x, t) without shear (frictionless) and without flow (impermeable).
    Across a thin layer the total normal stress is -P and the fluid pressure p = P at leading order; the
    horizontal equilibrium reduces to ``mu_s d^2 u / dzeta^2 = grad P`` (lubrication balance), solved here
    with u(0) = 0, du/dzeta(h) = 0. The fluid volume balance ``d/dt (div u + dw/dzeta) = k Laplacian p``,
    integrated across the thickness with no flux through either face, gives
    ``d/dt [w(h) + div int_0^h u dzeta] = k h Delta P``; from an undrained start (w = u = 0 at t = 0-)
    this is w(h, t) = -div int_0^h u dzeta + k h int_0^t Delta P dtau.

    Returns a dict of sympy expressions in x1, x2, zeta, t and the symbols h, mu_s, k, with P a function of
    (x1, x2, t) and ``I`` = int_0^t P dtau a function of (x1, x2, t): ``u_profile`` (the horizontal vector
    u(zeta)), ``u_top``, ``w_top``, ``symbols``.
    """
    x1, x2, zeta, t = sp.symbols("x1 x2 zeta t", real=True)
    h, mu_s, k = sp.symbols("h mu_s k", positive=True)
    P = sp.Function("P")(x1, x2, t)
    I = sp.Function("I")(x1, x2, t)  # int_0^t P dtau
    c1, c2 = sp.symbols("c1 c2")
    profile = []
    for x in (x1, x2):
        gradient = sp.diff(P, x)
        u = sp.integrate(sp.integrate(gradient / mu_s, zeta) + c1, zeta) + c2
        constants = sp.solve([u.subs(zeta, 0), sp.diff(u, zeta).subs(zeta, h)], [c1, c2], dict=True)[0]
        profile.append(sp.factor(u.subs(constants)))
    column = [sp.integrate(u, (zeta, 0, h)) for u in profile]
    divergence = sp.diff(column[0], x1) + sp.diff(column[1], x2)
    laplacian = lambda f: sp.diff(f, x1, 2) + sp.diff(f, x2, 2)  # noqa: E731
    w_top = sp.expand(-divergence + k * h * laplacian(I))
    return {"u_profile": sp.Matrix(profile), "u_top": sp.Matrix([sp.factor(u.subs(zeta, h)) for u in profile]),
            "w_top": w_top, "symbols": {"x1": x1, "x2": x2, "zeta": zeta, "t": t, "h": h, "mu_s": mu_s, "k": k,
                                        "P": P, "I": I}}


def gap_kinematics():
    """The height of a deformed cartilage surface above the spatial point x, to first order (``EqForPhi``).

    One horizontal coordinate suffices. The undeformed surface of bone 1 is z = -Phi(X) (``surfaces``); a
    small displacement of size lam moves the surface point X. Three readings of it:

    * ``printed``: the paper's ``pert_surfaces``, z = -Phi(x + u) + w;
    * ``horizontal``: u horizontal and w vertical; the point above x is the one that came from X with
      X + lam u(X) = x, so z = -Phi(X) + lam w(X);
    * ``tangent``: u along the surface and w along its normal, as in a thin layer bonded to a curved bone.

    Returns the first-order coefficient (d/dlam at lam = 0) of each height, as sympy expressions in x with
    Phi, u, w functions of x, and the second-order coefficient of ``horizontal`` (what linear theory drops).
    """
    x, lam = sp.symbols("x lam", real=True)
    Phi, u, w = (sp.Function(name)(x) for name in ("Phi", "u", "w"))
    printed = -Phi.subs(x, x + lam * u) + lam * w
    # X(x) = x - lam u(x) + lam^2 u(x) u'(x) + ..., the inverse of X -> X + lam u(X), by iteration to O(lam^2)
    X = x - lam * u + lam**2 * u * sp.diff(u, x)
    horizontal = -Phi.subs(x, X) + lam * w.subs(x, X)
    slope = sp.diff(Phi, x)
    norm = sp.sqrt(1 + slope**2)
    # the material point X moves by lam (u t + w n), t = (1, -Phi')/norm, n = (Phi', 1)/norm; invert for X(x)
    Xs = sp.Symbol("X", real=True)
    moved_x = Xs + lam * (u + w * slope).subs(x, Xs) / norm.subs(x, Xs)
    moved_z = -Phi.subs(x, Xs) + lam * (w - u * slope).subs(x, Xs) / norm.subs(x, Xs)
    # first order: X = x - lam (u + w Phi')/norm at x
    X1 = x - lam * ((u + w * slope) / norm)
    tangent = moved_z.subs(Xs, X1)
    first = {name: sp.simplify(sp.diff(expr, lam).subs(lam, 0).doit())
             for name, expr in (("printed", printed), ("horizontal", horizontal), ("tangent", tangent))}
    second = sp.simplify(sp.diff(horizontal, lam, 2).subs(lam, 0).doit() / 2)
    # the check that moved_x at X1 is x to first order (the inversion is right)
    residual = sp.simplify(sp.diff(moved_x.subs(Xs, X1), lam).subs(lam, 0).doit())
    if residual != 0:
        raise AssertionError(f"the inversion X(x) is wrong at first order: {residual}")
    return {"first": first, "second_horizontal": second, "symbols": {"x": x, "Phi": Phi, "u": u, "w": w}}


def physical_zero_order():
    """The zero-order view of a joint in SI units, as a sequence of sympy definitions: the physical explorer's formulas.

    Inputs (SI): thicknesses h1, h2, solid shear moduli mu1, mu2, permeabilities k1, k2, radii R11, R21 (bone 1,
    directions 1 and 2), R12, R22 (bone 2), a step load F from t = 0 and a time t. The mapping is that of
    :mod:`cartilage.physical`, through the same formulas (:mod:`cartilage.relations`: ``Phi_Eq``, ``m``, the derived
    ``chi``, ``TildePhi_Eq``): the model's x1 is the more curved direction, so A = max(A0, B0), B = min(A0, B0) of
    the gap's coefficients in the joint's directions.
    The zero-order solution under a step load has ``K F = F (1 + chi t)`` (``Operator``), so ``b_0(t)`` and
    ``beta_0_sol`` give the semi-axes; ``ee_2_0`` and ``delta_0`` the pressure at the centre at t = 0 and the
    approach (times A: delta_* = A delta).

    Returns ``symbols`` (the inputs), ``checks`` (pairs of a condition that must hold and what it means when it
    does not: a radius 0, a gap that does not open) and ``steps``, an ordered dict of definitions, each in the
    inputs and the names defined before it (sympy symbols of the same name): ``semi_axis_1_0``, ``semi_axis_2_0``,
    ``semi_axis_1_t``, ``semi_axis_2_t`` (m), ``peak_0`` (Pa), ``approach_0`` (m), ``strain_0``, ``strain_t``,
    ``e1``, ``e2_squared`` (B~/A~; e2 is its root where it is positive), ``mu`` (Pa/m^4), ``chi`` (1/s),
    ``creep_time`` (s; inf for impermeable layers), ``eps_hat``, ``h_over_b`` and ``swapped`` (1 when the joint's
    second direction is the more curved), and the quantities that the model's limits bound
    (:data:`cartilage.physical.LIMITS`): ``zone_over_radius_t`` (the largest semi-axis over radius at t) and
    ``time_over_drainage_t`` (t over the shortest lateral drainage time b^2 / (H_A k), with H_A = 2 mu_s: the
    explorer's layers are given by their shear moduli); ``strain_t`` and ``h_over_b`` (at t = 0, where it is
    largest) are the other two. :func:`evaluate_steps` evaluates them; ``tests/test_explorers.py`` checks them
    against :func:`cartilage.physical.solve`.
    """
    S = sp.Symbol
    h1, h2, mu1, mu2, F = sp.symbols("h1 h2 mu1 mu2 F", positive=True)
    k1, k2, t = sp.symbols("k1 k2 t", nonnegative=True)
    R11, R21, R12, R22 = sp.symbols("R11 R21 R12 R22", real=True)
    names = dict(h1=h1, h2=h2, mu1=mu1, mu2=mu2, k1=k1, k2=k2, R11=R11, R21=R21, R12=R12, R22=R22, F=F, t=t)
    swapped = S("B0") > S("A0")
    steps = _joint(names, swapped) | _zero_order(names) | _limits(names, swapped)
    checks = [(sp.Ne(R, 0), f"R{name} = 0: a radius must be non-zero (convex > 0, concave < 0)")
              for R, name in ((R11, "1 of bone 1"), (R21, "2 of bone 1"), (R12, "1 of bone 2"), (R22, "2 of bone 2"))]
    remedy = "a concave bone needs a larger radius than the convex one facing it"
    checks += [(steps["A0"] > 0, f"the gap does not open along the joint's first direction (A <= 0): {remedy}"),
               (steps["B0"] > 0, f"the gap does not open along the joint's second direction (B <= 0): {remedy}")]
    return {"symbols": names, "checks": checks, "steps": steps}


def _joint(v, swapped):
    """The joint's groups: the gap on the model's axes (x1 the more curved), m, chi, mu, e1, A~ and B~."""
    S, r = sp.Symbol, relations
    t1, t2 = r.tangential(v["h1"], v["mu1"]), r.tangential(v["h2"], v["mu2"])
    along_1 = r.tangential_coefficient(t1, v["R11"], t2, v["R12"])  # TildePhi_Eq along the joint's directions
    along_2 = r.tangential_coefficient(t1, v["R21"], t2, v["R22"])
    return {
        "A0": r.gap_coefficient(v["R11"], v["R12"]),  # Phi_Eq along the joint's first direction
        "B0": r.gap_coefficient(v["R21"], v["R22"]),
        "A": sp.Max(S("A0"), S("B0")), "B": sp.Min(S("A0"), S("B0")),
        "At": sp.Piecewise((along_2, swapped), (along_1, True)),
        "Bt": sp.Piecewise((along_1, swapped), (along_2, True)),
        "m": r.stiffness(r.compliance(v["h1"], v["mu1"]), r.compliance(v["h2"], v["mu2"])),
        "chi": r.creep_rate(S("m"), r.flow(v["h1"], v["k1"]), r.flow(v["h2"], v["k2"])),
        "mu": S("A") * S("m"),
        "e1": sp.sqrt(S("B") / S("A")),
    }


def _zero_order(v):
    """The zero-order closed form under a step load, K F = F (1 + chi t): sizes, peak, approach, strain."""
    S, r = sp.Symbol, relations
    A, mu, beta, b0, bt = (S(n) for n in ("A", "mu", "beta", "b0", "bt"))
    kappa = r.kappa(mu, beta, pi=sp.pi)
    approach = A * r.approach_factor(beta)  # delta_* / b0^2
    return {
        "beta": r.beta0(S("e1"), sqrt=sp.sqrt),
        "b0": (v["F"] / kappa) ** sp.Rational(1, 6),  # b_0(t) at t = 0
        "bt": (v["F"] * (1 + S("chi") * v["t"]) / kappa) ** sp.Rational(1, 6),
        "semi_axis_1_0": b0, "semi_axis_2_0": b0 / beta, "semi_axis_1_t": bt, "semi_axis_2_t": bt / beta,
        "peak_0": mu * r.peak_factor(beta) * b0**4,  # P = p = eta0 at the centre at t = 0
        "approach_0": approach * b0**2,
        "strain_0": approach * b0**2 / (v["h1"] + v["h2"]),
        "strain_t": approach * bt**2 / (v["h1"] + v["h2"]),
        "e2_squared": S("Bt") / S("At"),
        "creep_time": sp.Piecewise((1 / S("chi"), S("chi") > 0), (sp.oo, True)),
        "eps_hat": -S("At") / A * mu ** sp.Rational(2, 3) * v["F"] ** sp.Rational(1, 3),  # eps = -s A~/A, s = +1
        "h_over_b": sp.Max(v["h1"], v["h2"]) / b0,
    }


def _limits(v, swapped):
    """The quantities that cartilage.physical.LIMITS bound, beyond strain_t and h_over_b."""
    bt, beta = sp.Symbol("bt"), sp.Symbol("beta")
    R = {n: sp.Abs(v[n]) for n in ("R11", "R12", "R21", "R22")}
    return {
        "swapped": sp.Piecewise((1, swapped), (0, True)),
        # the semi-axes along the joint's first and second directions, over each bone's radius there
        "zone_over_radius_t": sp.Piecewise(
            (sp.Max(bt / beta / R["R11"], bt / beta / R["R12"], bt / R["R21"], bt / R["R22"]), swapped),
            (sp.Max(bt / R["R11"], bt / R["R12"], bt / beta / R["R21"], bt / beta / R["R22"]), True)),
        "time_over_drainage_t": v["t"] * sp.Max(2 * v["mu1"] * v["k1"], 2 * v["mu2"] * v["k2"]) / bt**2,
    }


def evaluate_steps(definitions: dict, values: dict) -> dict:
    """Evaluate :func:`physical_zero_order` at inputs ``values`` (floats keyed by input name), in floating point,
    in the order of its steps: a dict of floats; ``{"invalid": message}`` if a check fails (as in the browser)."""
    env = {definitions["symbols"][k]: sp.Float(v, 30) for k, v in values.items()}
    for condition, message in definitions["checks"]:
        if condition.subs(env) is not sp.true:
            return {"invalid": message}
    out = {}
    for name, expr in definitions["steps"].items():
        value = expr.subs(env).evalf(30)
        env[sp.Symbol(name)] = value
        out[name] = float(value)
    return out



def tangential_first_order():
    """The effect of a kinematic term in the gap of one incompressible elastic thin layer, to first order (sympy).

    Axisymmetric, at the elastic instant: the layer's compression ``w = -c Lap p`` with ``c = h^3 / 3 mu_s``
    (``EqForW`` with ``m_inf``), its surface's outward tangential displacement ``-ell p'`` with ``ell = h^2 / 2 mu_s``
    (``EqForU``), and a gap closed by ``w`` less ``kappa r`` times that displacement (``EqForPhi`` with a
    kinematic coefficient kappa: the curvature that the displacement moves the point across), in the zone r < a::

        -c (p'' + p'/r) = delta - A r^2 + kappa ell r p',   p(a) = p'(a) = 0.

    The zero-order solution is ``p0 = A (a^2 - r^2)^2 / 16 c`` with ``a^2 = 2 delta / A``; the first-order one
    solves the same equation with ``kappa ell r p0'`` as a source. At equal force F = 2 pi int p r dr the relative
    changes of approach, contact radius and peak pressure are coefficients times ``kappa delta / (A h)``, returned
    by name (``approach``, ``contact_radius``, ``peak_pressure``), with the steps (``p0``, ``p1``, ``delta_of_a``,
    ``force_of_a``).
    """
    r, a, A, c, d, lam, h, kappa = sp.symbols("r a A c delta lambda h kappa", positive=True)
    lead = A * (a**2 - r**2) ** 2 / (16 * c)  # p0 once p0'(a) = 0 (a^2 = 2 delta / A)
    out = _first_order_at_equal_force(lam * c * r * sp.diff(lead, r), lam, r, a, A, c, d)  # lambda = kappa ell / c
    # lambda = kappa ell / c = 3 kappa / 2h and a0^2 = 2 delta / A: per unit kappa delta / (A h)
    unit = {lam: 3 * kappa / (2 * h), out["a0"]: sp.sqrt(2 * d / A)}
    per = kappa * d / (A * h)
    return {**{q: sp.simplify((out[q] * lam).subs(unit) / per) for q in ("approach", "contact_radius",
                                                                          "peak_pressure")},
            "p0": lead, "p1": out["p1"], "delta_of_a": out["delta_of_a"], "force_of_a": out["force_of_a"]}


def consistent_gap():
    """The height of a thin layer's deformed surface above a spatial point, to second order in the displacement.

    The layer's surface is z = -Phi(X); its point X moves by lam (u t + w n), u along the surface and w along its
    normal (away from the bone), as in a thin layer bonded to a curved bone. Around the spatial point x0 the fields
    are their Taylor polynomials (Phi to second order, u and w to first: enough for the terms kept), so that the
    inversion x0 = X + lam (...) and the expansion are algebraic. Returns the first- and second-order coefficients
    of the height at x0 (``first``, ``second``) and the second-order one where the surface is level
    (``second_level``, Phi' = 0), in the symbols ``Phi0, Phi1, Phi2`` (Phi and its derivatives at x0), ``u0, u1``,
    ``w0, w1`` (the keys of ``symbols``), which print as the text writes them: Phi, Phi', Phi'', u, u', w, w'.

    The result: first order ``w sqrt(1 + Phi'^2)`` (a displacement along the surface moves it along itself); second
    order, on a level surface, ``-u w' + Phi'' u^2 / 2``. With a thin layer's fields (u = -ell grad P with
    ell = h^2 / 2 mu_s, ``EqForU``;
    w of the size of the approach, over the zone a) the first of these is of relative size the strain, the second
    of the strain squared: to first order in the strain the height is ``-Phi + w - u . grad w``, and summed over the
    two layers, with each layer's share w_n = f_n w of the normal displacement and grad w = grad Phi in the zone,
    the contact condition reads ``delta_* + w = Phi + sum u_n . grad w_n = Phi - ell_bar grad Phi . grad P`` with
    ``ell_bar = sum ell_n f_n`` (``relations.consistent_weight``): the paper's sign s = -1 with Phi~ = ell_bar Phi.
    """
    lam, d = sp.symbols("lam d", real=True)  # d = X - x0
    # named as the text writes them (sympy prints a symbol's name as it is): Phi and its derivatives at x0, u, w
    P0, P1, P2, u0, u1, w0, w1 = (sp.Symbol(name, real=True) for name in
                                  ("\\Phi", "\\Phi'", "\\Phi''", "u", "u'", "w", "w'"))
    Phi = P0 + P1 * d + P2 * d**2 / 2
    u, w = u0 + u1 * d, w0 + w1 * d
    slope = sp.diff(Phi, d)
    norm = sp.sqrt(1 + slope**2)
    moved_x = d + lam * (u + w * slope) / norm  # horizontal position, from x0
    moved_z = -Phi + lam * (w - u * slope) / norm
    a1, a2 = sp.symbols("a1 a2")
    equation = sp.expand(sp.series(moved_x.subs(d, lam * a1 + lam**2 * a2), lam, 0, 3).removeO())
    s1 = sp.solve(equation.coeff(lam, 1), a1)[0]
    s2 = sp.solve(sp.expand(equation.subs(a1, s1)).coeff(lam, 2), a2)[0]
    height = sp.expand(sp.series(moved_z.subs(d, lam * s1 + lam**2 * s2), lam, 0, 3).removeO())
    first, second = sp.simplify(height.coeff(lam, 1)), sp.simplify(height.coeff(lam, 2))
    return {"first": first, "second": second, "second_level": sp.expand(second.subs(P1, 0)),
            "symbols": dict(zip(("Phi0", "Phi1", "Phi2", "u0", "u1", "w0", "w1"), (P0, P1, P2, u0, u1, w0, w1),
                                strict=True))}


def shear_thinning():
    """The extra thinning of a bonded incompressible thin layer under a surface shear traction (sympy).

    Axisymmetric lubrication balance ``mu_s u_zz = p'`` across the layer 0 < z < h (z from the bone), bonded,
    u(0) = 0, now with a shear traction T(r) on its surface, ``mu_s u_z(h) = T`` (outwards positive).
    Incompressibility gives the compression ``(1/r) (r int_0^h u dz)'``. Returns ``u_top`` and ``compression``: the
    pressure's ``-(h^3/3 mu_s) Lap p`` (``EqForW``) plus ``(h^2/2 mu_s) (1/r)(r T)'``; and ``inclined``, that extra
    term for the traction of a frictionless contact whose normal is inclined by r/R to the layer's (T = p r / R):
    ``(h^2 / 2 mu_s R) (2 p + r p')``. ``symbols``: ``r, h, mu_s, R, p, T``.
    """
    r, z, h, G, R = sp.symbols("r z h mu_s R", positive=True)  # G: the solid's shear modulus mu_s
    p, tau = sp.Function("P")(r), sp.Function("T")(r)  # the contact pressure P (as in EqForW), the shear T
    slope, shear = sp.symbols("slope shear")  # p'(r) and T(r), constants across the layer
    u = sp.Function("u")
    profile = sp.dsolve(sp.Eq(G * u(z).diff(z, 2), slope), u(z), ics={u(0): 0, u(z).diff(z).subs(z, h): shear / G})
    profile = sp.expand(profile.rhs.subs({slope: p.diff(r), shear: tau}))
    flux = sp.integrate(profile, (z, 0, h))
    compression = sp.expand(sp.diff(r * flux, r) / r)
    inclined = sp.expand(compression.subs(tau, p * r / R).doit() - compression.subs(tau, 0).doit())
    return {"u_top": sp.simplify(profile.subs(z, h)), "compression": compression, "inclined": sp.simplify(inclined),
            "symbols": {"r": r, "h": h, "mu_s": G, "R": R, "p": p, "T": tau}}


def traction_first_order():
    """The effect of a zero-order term ``gamma p`` in the thin-layer contact problem, to first order in gamma (sympy).

    ``-c (p'' + p'/r) + gamma p = delta - A r^2`` in the zone, p(a) = p'(a) = 0: what remains of the inclined
    traction (:func:`shear_thinning`) once its ``r p'`` part has cancelled the kinematic term of
    :func:`tangential_first_order` (for one layer against a rigid body, gamma = 2 ell / R, ell = h^2 / 2 mu_s).
    Returns the relative changes at equal force of approach, contact radius and peak pressure per unit
    ``gamma a0^2 / c`` (a0^2 = 2 delta / A).
    """
    r, a, A, c, d, mu = sp.symbols("r a A c delta gamma", positive=True)
    lead = A * (a**2 - r**2) ** 2 / (16 * c)
    out = _first_order_at_equal_force(-mu * lead, mu, r, a, A, c, d)
    unit = out["a0"] ** 2 / c
    return {**{q: sp.simplify(out[q] / unit) for q in ("approach", "contact_radius", "peak_pressure")},
            "p1": out["p1"], "delta_of_a": out["delta_of_a"]}


def _first_order_at_equal_force(source, small, r, a, A, c, d):
    """The thin-layer contact problem ``-c (p'' + p'/r) = delta - A r^2 + source`` in the zone r < a with
    p(a) = p'(a) = 0, ``source`` a first-order term in the symbol ``small``: its solution regular on the axis, the
    approach and force as functions of a, and the first-order relative changes at equal force (a = a0 (1 + small
    x)) of the contact radius, the approach and the peak pressure, as coefficients of ``small``."""
    p0 = ((d / 4) * (a**2 - r**2) - (A / 16) * (a**4 - r**4)) / c  # the regular solution with p(a) = 0
    f = sp.Function("f")
    general = sp.dsolve(sp.Eq(-c * (f(r).diff(r, 2) + f(r).diff(r) / r), source), f(r)).rhs
    # the particular solution regular on the axis: no constant (fixed by p(a) = 0 below), no log r
    particular = sp.expand(general.subs({sp.Symbol("C1"): 0, sp.Symbol("C2"): 0}))
    particular = sp.expand(sum(term for term in sp.Add.make_args(particular) if not term.has(sp.log)))
    p1 = particular - particular.subs(r, a)
    p = p0 + p1
    delta_of_a = sp.solve(sp.Eq(sp.diff(p, r).subs(r, a), 0), d)[0]
    force_of_a = sp.factor(sp.expand(2 * sp.pi * sp.integrate(p * r, (r, 0, a)).subs(d, delta_of_a)))
    # at equal force: a = a0 (1 + small x); the force's first-order term must vanish
    a0, xi = sp.symbols("a0 x")
    series = sp.series(force_of_a.subs(a, a0 * (1 + small * xi)), small, 0, 2).removeO()
    x_sol = sp.solve(sp.expand(series).coeff(small, 1), xi)[0]
    delta0 = delta_of_a.subs({small: 0, a: a0})
    d_rel = sp.series(delta_of_a.subs(a, a0 * (1 + small * x_sol)), small, 0, 2).removeO().coeff(small, 1) / delta0
    peak = p.subs(r, 0).subs(d, delta_of_a)
    peak0 = peak.subs({small: 0, a: a0})
    p_rel = sp.series(peak.subs(a, a0 * (1 + small * x_sol)), small, 0, 2).removeO().coeff(small, 1) / peak0
    return {"a0": a0, "contact_radius": x_sol, "approach": d_rel, "peak_pressure": p_rel, "p1": p1,
            "delta_of_a": delta_of_a, "force_of_a": force_of_a}
