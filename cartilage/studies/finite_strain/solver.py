"""The axisymmetric finite-element peer: incompressible layers on rigid bones in frictionless contact (NGSolve).

A layer of uniform thickness bonded to a rigid bone that is a sphere (convex or concave) or a plane, against a
rigid body without a layer (a plane or a paraboloid); in the meridian plane (r, z), axisymmetric about z. (Two
deformable layers would need the contact pairs of NGSolve's ``ContactBoundary``, whose ``Update`` with the
displacement crashes in NGSolve 6.2.2608: :func:`solve` refuses them.) The two contact surfaces touch at the origin
at zero approach; the rigid body moves down by the approach delta (displacement control), the bone is fixed. At the
elastic instant a biphasic layer with incompressible constituents is an incompressible elastic solid, so the layer
is one, with shear modulus G, in one of five formulations (:data:`MODELS`):

* ``"linear"`` (L): linear elasticity, ``W = G eps:eps - p tr eps``, and the linearised gap of small-displacement
  contact: the vertical distance of the undeformed surfaces at the same radius, minus the vertical displacements of
  the surface points there (against a rigid body, of the layer's point);
* ``"linear-normal"`` (L0): the same with each layer's displacement *normal to its bone* in place of its vertical one:
  the kinematics of the paper's model without its tangential term (``EqForW`` enters the gap, ``EqForU`` does not);
* ``"linear-exact-gap"`` (LG): linear elasticity with the exact gap between the deformed surfaces: the contact
  kinematics of finite strain without its bulk nonlinearity, which isolates what the paper's tangential term is about;
* ``"neo-hookean"`` (N): finite strain, ``W = G/2 (tr C - 3) - p (J - 1)``, and the exact gap between the deformed
  surfaces;
* ``"mooney-rivlin"`` (N'): finite strain, ``W = C1 (I1 - 3) + C2 (I2 - 3) - p (J - 1)`` with ``C1 = C2 = G/4``, the
  same small-strain shear modulus ``G = 2 (C1 + C2)``, and the exact gap.

Displacement and pressure are Taylor-Hood P2-P1 on a structured triangular mesh in polar coordinates about each
bone's centre, with straight-sided elements whose vertices lie on the exact circles (over an element of length ds the
chord departs from the circle by ds^2 / 8R: with 48 elements across the zone, 2e-4 of the approach). Contact is a
penalty ``k/2 <penetration>^2`` per reference area, with k a large multiple (``Setup.penalty``) of the layer's
stiffness over the zone, G a^2 / h^3; against the rigid body the gap is analytic. The penalty's kink is smoothed
over a width :data:`SMOOTHING` times the approach. Each approach is one Newton solve (UMFPACK, a line search on the
residual), continued from the last; a step that fails is halved.

Lengths are in units of a chosen radius, moduli in units of a layer's G: forces are over G R^2, pressures over G.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import require

require("ngsolve", __name__)

# ruff: noqa: E402 (NGSolve is imported once it is known to be there)
from netgen.csg import Pnt
from netgen.meshing import Element1D, Element2D, FaceDescriptor, MeshPoint
from netgen.meshing import Mesh as NetgenMesh
from ngsolve import (
    BND,
    CF,
    H1,
    BilinearForm,
    Det,
    GridFunction,
    InnerProduct,
    Integrate,
    Mesh,
    Norm,
    Parameter,
    Trace,
    Variation,
    VectorH1,
    ds,
    dx,
    grad,
    ngsglobals,
    sqrt,
    x,
    y,
)

from ...errors import ConvergenceError

__all__ = ["Body", "Setup", "MODELS", "solve", "mesh_for", "pressure_loaded"]

ngsglobals.msg_level = 0

#: the five formulations (module docstring)
MODELS = ("linear-normal", "linear", "linear-exact-gap", "neo-hookean", "mooney-rivlin")
FINITE = ("neo-hookean", "mooney-rivlin")  # finite-strain stored energy
EXACT = ("linear-exact-gap",) + FINITE  # the exact gap between the deformed surfaces
#: the width of the penalty's smoothed kink, over the approach (a penetration is about 1e-2 of it)
SMOOTHING = 1e-4
#: how often in a row a failed continuation step is halved before the peer gives up
MAX_HALVINGS = 4


@dataclass(frozen=True)
class Body:
    """A layer bonded to a rigid bone, or a rigid body.

    ``radius``: the radius of curvature of the body's contact *surface* (the layer's free surface, or the rigid
    body's): positive convex, negative concave, ``math.inf`` flat; the bone's radius is ``radius - thickness`` for a
    convex layer and ``radius + thickness`` (in size) for a concave one. ``thickness``: the layer's; 0 for a rigid
    body, whose surface is then the paraboloid ``r^2 / (2 radius)`` or a plane. ``shear_modulus``: the layer's G.
    """

    radius: float
    thickness: float = 0.0
    shear_modulus: float = 1.0

    @property
    def rigid(self) -> bool:
        return self.thickness == 0.0

    def curvature(self) -> float:
        return 0.0 if math.isinf(self.radius) else 1.0 / self.radius


@dataclass(frozen=True)
class Setup:
    """Two bodies in contact (``lower`` must be a layer), the approaches to solve at (increasing), the mesh and the
    penalty. ``level`` sets the mesh: ``4 * 2^level`` elements through each layer and ``24 * 2^level`` along the
    widest thin-layer contact radius; ``penalty`` multiplies the stiffness G a^2 / h^3 of the softer layer."""

    lower: Body
    upper: Body
    approaches: tuple
    level: int = 1
    penalty: float = 1e4
    margin: float = 10.0  # the free layer beyond the zone, in thicknesses

    @property
    def gap_coefficient(self) -> float:
        """A of the undeformed gap ``A r^2`` (``Phi_Eq``, axisymmetric)."""
        return 0.5 * (self.lower.curvature() + self.upper.curvature())

    def thin_radius(self, approach) -> float:
        """The thin-layer contact radius at an approach, ``sqrt(2 delta / A)`` (``delta_0`` with beta = 1)."""
        return math.sqrt(2.0 * approach / self.gap_coefficient)

    @property
    def layers(self) -> dict:
        return {side: body for side, body in (("lower", self.lower), ("upper", self.upper)) if not body.rigid}


def _stations(a_fine, length, n_fine):
    """Arc-length stations along a contact surface: uniform up to a_fine, then growing by 15 % up to length."""
    s = list(np.linspace(0.0, a_fine, n_fine + 1))
    step = a_fine / n_fine
    while s[-1] < length:
        step *= 1.15
        s.append(s[-1] + step)
    return np.array(s)


def _up(side: str) -> float:
    """+1 for the lower body (its surface faces up, towards the other), -1 for the upper."""
    return 1.0 if side == "lower" else -1.0


def _positions(body: Body, side: str, s, zeta):
    """(r, z) at arc length s along the contact surface and depth zeta (0 at the surface, h at the bone) into the
    layer; the surface's apex is the origin."""
    up = _up(side)
    S, Z = np.meshgrid(s, zeta, indexing="ij")
    if math.isinf(body.radius):
        return S, -up * Z
    R = body.radius
    centre = -up * R  # the centre of the surface's circle, on the axis
    theta = S / abs(R)
    rho = abs(R) - np.sign(R) * Z  # into a convex layer is towards the centre, into a concave one away from it
    return rho * np.sin(theta), centre + up * np.sign(R) * rho * np.cos(theta)


def stations(setup: Setup, a_max: float | None = None):
    """The arc-length stations of the mesh's vertices along the contact surfaces."""
    a_max = setup.thin_radius(max(setup.approaches)) if a_max is None else a_max
    h_max = max(b.thickness for b in setup.layers.values())
    return _stations(1.25 * a_max, 1.25 * a_max + setup.margin * h_max, int(round(1.25 * 24 * 2**setup.level)))


def mesh_for(setup: Setup, a_max: float | None = None):
    """The structured mesh of the setup's layers (module docstring): materials ``lower`` (and ``upper``); boundaries
    ``surface_lower``, ``surface_upper`` (contact), ``bone_lower``, ``bone_upper`` (bonded), ``axis`` and ``side``."""
    n_h = 4 * 2**setup.level
    s = stations(setup, a_max)
    m = NetgenMesh(dim=2)
    names = ("surface_lower", "surface_upper", "bone_lower", "bone_upper", "axis", "side")
    bc = {name: k + 1 for k, name in enumerate(names)}
    for k, (side, body) in enumerate(setup.layers.items(), start=1):
        m.Add(FaceDescriptor(surfnr=k, domin=k, bc=k))
        m.SetMaterial(k, side)
        zeta = body.thickness * np.linspace(0.0, 1.0, n_h + 1)
        R, Z = _positions(body, side, s, zeta)
        ids = [[m.Add(MeshPoint(Pnt(float(R[i, j]), float(Z[i, j]), 0.0))) for j in range(zeta.size)]
               for i in range(s.size)]
        for i in range(s.size - 1):
            for j in range(zeta.size - 1):
                p00, p10, p01, p11 = ids[i][j], ids[i + 1][j], ids[i][j + 1], ids[i + 1][j + 1]
                for tri in ([p00, p11, p10], [p00, p01, p11]):
                    m.Add(Element2D(k, tri if side == "lower" else tri[::-1]))  # counter-clockwise in (r, z)
        for i in range(s.size - 1):
            m.Add(Element1D([ids[i][0], ids[i + 1][0]], index=bc[f"surface_{side}"]))
            m.Add(Element1D([ids[i][-1], ids[i + 1][-1]], index=bc[f"bone_{side}"]))
        for j in range(zeta.size - 1):
            m.Add(Element1D([ids[0][j], ids[0][j + 1]], index=bc["axis"]))
            m.Add(Element1D([ids[-1][j], ids[-1][j + 1]], index=bc["side"]))
    for name, k in bc.items():
        m.SetBCName(k - 1, name)
    return Mesh(m)


def _F(u):
    """The deformation gradient in (r, z, hoop) of an axisymmetric displacement (u_r, u_z)."""
    g = grad(u)
    return CF((1 + g[0, 0], g[0, 1], 0, g[1, 0], 1 + g[1, 1], 0, 0, 0, 1 + u[0] / x), dims=(3, 3))


def _strain(u):
    g = grad(u)
    e = 0.5 * (g[0, 1] + g[1, 0])
    return CF((g[0, 0], e, 0, e, g[1, 1], 0, 0, 0, u[0] / x), dims=(3, 3))


def _energy(model, u, p, G):
    """The stored energy density of a layer, with the Lagrange multiplier p of incompressibility."""
    if model not in FINITE:
        e = _strain(u)
        return G * InnerProduct(e, e) - p * Trace(e)
    F = _F(u)
    C = F.trans * F
    I1 = Trace(C)
    if model == "neo-hookean":
        W = G / 2 * (I1 - 3)
    else:
        I2 = 0.5 * (I1 * I1 - InnerProduct(C, C))
        W = G / 4 * (I1 - 3) + G / 4 * (I2 - 3)
    return W - p * (Det(F) - 1)


def _unloaded_pressure(model, G):
    """The Lagrange multiplier of the unloaded state, where the Cauchy stress 2 C1 - 2 C2 - p must vanish."""
    # neo-Hookean sigma = G B - p I; Mooney-Rivlin sigma = 2 C1 B + 2 C2 (I1 B - B^2) - p I, at B = I: 2 C1 + 4 C2
    return {"neo-hookean": G, "mooney-rivlin": 1.5 * G}.get(model, 0.0)


def _cauchy(model, u, p, G):
    """The Cauchy stress (2 x 2 in r, z) of a layer."""
    if model not in FINITE:
        e = _strain(u)
        return (2 * G * e - p * CF((1, 0, 0, 0, 1, 0, 0, 0, 1), dims=(3, 3)))[0:2, 0:2]
    F = _F(u)
    B = F * F.trans
    eye = CF((1, 0, 0, 0, 1, 0, 0, 0, 1), dims=(3, 3))
    if model == "neo-hookean":
        sigma = G * B - p * eye
    else:  # W = C1 (I1 - 3) + C2 (I2 - 3) - p (J - 1): sigma = 2 C1 B + 2 C2 (I1 B - B^2) - p I (J = 1)
        sigma = G / 2 * B + G / 2 * (Trace(B) * B - B * B) - p * eye
    return sigma[0:2, 0:2]


def _normal(body: Body, side: str, X):
    """The unit normal of the undeformed surface through the reference point X, towards the other body."""
    up = _up(side)
    if math.isinf(body.radius):
        return CF((0, up))
    centre = CF((0, -up * body.radius))
    d = X - centre
    return (1.0 if body.radius > 0 else -1.0) * d / Norm(d)


def _penetration(setup: Setup, model: str, u, delta, X):
    """The penetration of the layer's surface point X (displaced by u) into the rigid body (positive: overlap).

    The rigid surface is z = r^2 / (2 R) - delta: for LG, N and N' at the deformed point (the exact gap); for L the
    vertical displacement at X; for L0 the displacement normal to the bone.
    """
    kappa = setup.upper.curvature()
    if model in EXACT:
        xr, xz = X[0] + u[0], X[1] + u[1]
        return xz - (0.5 * kappa * xr * xr - delta)
    w = u[1] if model == "linear" else InnerProduct(u, _normal(setup.lower, "lower", X))
    return X[1] + w - (0.5 * kappa * X[0] * X[0] - delta)


def solve(setup: Setup, model: str, progress=None, tol: float = 1e-10, max_newton: int = 20,
          samples: int = 400, partial: bool = False) -> dict:
    """Solve the setup at each of ``setup.approaches`` in ``model`` (:data:`MODELS`).

    Returns lists over the approaches: ``approach``; ``force``, the reaction of the lower bone by virtual work;
    ``force_contact``, the integral of the contact traction (against a rigid body); ``contact_radius``, where the
    surfaces part (current configuration for N and N'); ``peak_pressure``, the contact pressure on the axis, from the
    lower layer's Cauchy stress there; ``newton``, iterations; ``incompressibility``, the root-mean-square of J - 1
    (tr eps for L, L0) over the layers, relative to the mean strain; and ``surface`` at the last approach: the lower
    surface's reference radius, displacement (u_r, u_z) and its components along and normal to the bone, with the
    contact pressure. A step that Newton does not converge is halved, up to :data:`MAX_HALVINGS` times in a row; then
    ConvergenceError, or with ``partial`` (and at least one approach done) the approaches done so far and
    ``failed_at``, the approach that was not reached.
    """
    if model not in MODELS:
        raise ValueError(f"model = {model!r} is not one of {', '.join(MODELS)}")
    approaches = np.asarray(setup.approaches, dtype=float)
    if approaches.ndim != 1 or approaches.size == 0 or np.any(approaches <= 0) or np.any(np.diff(approaches) <= 0):
        raise ValueError(f"setup.approaches must be positive and increasing, got {setup.approaches}")
    if setup.lower.rigid:
        raise ValueError("setup.lower must be a layer (thickness > 0)")
    if not setup.upper.rigid:
        raise NotImplementedError("setup.upper must be rigid (thickness = 0): two deformable layers need the contact "
                                  "pairs of NGSolve's ContactBoundary, whose Update with the displacement crashes "
                                  "(segmentation fault, NGSolve 6.2.2608); not solved here")
    mesh = mesh_for(setup)
    layers = setup.layers
    G = {side: body.shear_modulus for side, body in layers.items()}
    V = VectorH1(mesh, order=2, dirichletx="axis|bone_lower|bone_upper", dirichlety="bone_lower|bone_upper")
    fes = V * H1(mesh, order=1)
    (u, p), _ = fes.TnT()
    gfu = GridFunction(fes)
    gu, gp = gfu.components
    X = CF((x, y))
    delta = Parameter(0.0)
    a_max = setup.thin_radius(approaches[-1])
    h_max = max(b.thickness for b in layers.values())
    k = setup.penalty * min(G.values()) * a_max**2 / h_max**3
    a = BilinearForm(fes, symmetric=True)
    a += Variation(2 * math.pi * x * mesh.MaterialCF({s: _energy(model, u, p, G[s]) for s in layers}) * dx)
    pen = _penetration(setup, model, u, delta, X)
    a += Variation(2 * math.pi * x * 0.5 * k * _positive(pen, SMOOTHING * delta) ** 2 * ds("surface_lower"))
    gp.Set(mesh.MaterialCF({s: _unloaded_pressure(model, G[s]) for s in layers}))
    bone = GridFunction(fes)  # the virtual displacement (0, 1) of the lower bone: its reaction, by virtual work
    bone.components[0].Set(CF((0, 1)), definedon=mesh.Boundaries("bone_lower"))
    res, du = gfu.vec.CreateVector(), gfu.vec.CreateVector()
    free = fes.FreeDofs()
    out = {key: [] for key in ("approach", "force", "force_contact", "contact_radius", "peak_pressure", "newton",
                               "incompressibility", "penetration")}

    def newton(value):
        """Newton at one approach from the current state: (iterations, history), iterations 0 if it failed."""
        delta.Set(float(value))
        history = []
        for it in range(1, max_newton + 1):
            a.AssembleLinearization(gfu.vec)
            a.Apply(gfu.vec, res)
            du.data = a.mat.Inverse(free, inverse="umfpack") * res
            size = math.sqrt(abs(InnerProduct(du, res)))
            history.append(size)
            if not math.isfinite(size):
                return 0, history
            _line_search(a, gfu, du, res, free)
            if size < tol * math.sqrt(abs(out["force"][-1] if out["force"] else 1.0) * value) or size < 1e-14:
                return it, history
        return 0, history

    previous = 0.0
    saved = gfu.vec.CreateVector()
    for value in approaches:
        # continuation: on a failure, go back to the last converged state and take half the step first
        pending, total, halvings = [float(value)], 0, 0
        while pending:
            step = pending[-1]
            saved.data = gfu.vec
            it, history = newton(step)
            if it:
                total += it
                previous = pending.pop()
                halvings = 0  # the budget is for consecutive failures: a long path may halve many times
                continue
            gfu.vec.data = saved
            halvings += 1
            if halvings > MAX_HALVINGS and partial and out["approach"]:
                out["failed_at"] = float(value)
                break
            if halvings > MAX_HALVINGS:
                raise ConvergenceError(f"the finite-element peer ({model}) did not converge at approach {value:g} "
                                       f"after {MAX_HALVINGS} halvings of the step: the Newton update's energy norm "
                                       f"is {history[-1]:.2e} after {max_newton} iterations", history)
            pending.append(0.5 * (previous + step))
        if "failed_at" in out:
            break
        it = total
        a.Apply(gfu.vec, res)
        out["approach"].append(float(value))
        out["force"].append(float(InnerProduct(res, bone.vec)))
        out["newton"].append(it)
        measured = _measure(setup, model, mesh, gu, gp, G, delta, k, X, value, a_max, samples)
        for key, item in measured.items():
            out.setdefault(key, [])
            if key == "surface":
                out["surface"] = item
            else:
                out[key].append(item)
        if progress:
            progress(f"{model}: approach {value:.4g}, force {out['force'][-1]:.5g}, {it} Newton iterations")
    out["mesh"] = {"elements": mesh.ne, "dofs": fes.ndof, "level": setup.level, "penalty": setup.penalty,
                   "penalty_stiffness": k}
    return out


def _positive(g, width):
    """A smooth positive part, (g + sqrt(g^2 + width^2)) / 2: the penalty's kink at g = 0 made a curve of the given
    width, so that Newton's active set cannot cycle between two states (it did, with the sharp kink)."""
    return 0.5 * (g + sqrt(g * g + width * width))


def _residual_norm(a, vec, res, free):
    a.Apply(vec, res)
    values = np.asarray(res.FV())[np.asarray(list(free), dtype=bool)]
    return float(np.linalg.norm(values))


def _line_search(a, gfu, du, res, free, halvings=12):
    """u -= t du with the largest t = 1, 1/2, 1/4, ... that lowers the norm of the free residual (the penalty's
    active set can make the full Newton step cycle); the full step if none does."""
    start = gfu.vec.CreateVector()
    start.data = gfu.vec
    before = _residual_norm(a, gfu.vec, res, free)
    t = 1.0
    for _ in range(halvings):
        gfu.vec.data = start - t * du
        if _residual_norm(a, gfu.vec, res, free) < before:
            return t
        t *= 0.5
    gfu.vec.data = start - du
    return 1.0


def _surface_points(setup: Setup, samples: int, extent: float, a_max=None):
    """Reference points on the lower surface, from the axis to arc length ``extent``: on the chords between the
    mesh's vertices (which lie on the circle), where the mesh has them."""
    body = setup.lower
    s = np.linspace(0.0, extent, samples)
    vertices = stations(setup, a_max)
    R, Z = _positions(body, "lower", vertices, np.zeros(1))
    return np.interp(s, vertices, R[:, 0]), np.interp(s, vertices, Z[:, 0]), s


def _measure(setup, model, mesh, gu, gp, G, delta, k, X, value, a_max, samples):
    """The quantities of :func:`solve` at one approach."""
    lower = setup.lower
    exact = model in EXACT
    sigma = _cauchy(model, gu, gp, G["lower"])
    pen = _penetration(setup, model, gu, delta, X)
    force_contact = Integrate(2 * math.pi * x * k * _positive(pen, SMOOTHING * delta), mesh, BND,
                              definedon=mesh.Boundaries("surface_lower"), order=10)
    extent = 1.2 * a_max
    r0, z0, s = _surface_points(setup, samples, extent, a_max)
    # evaluate just inside the layer (a millionth of its thickness), where the point search cannot miss
    n = _normal_numpy(lower, "lower", r0, z0)
    inside = 1e-6 * lower.thickness
    # and a millionth of the zone off the axis, where the hoop strain u_r / r is 0 / 0
    pts = mesh(np.maximum(r0 - inside * n[0], 1e-6 * a_max), z0 - inside * n[1])
    disp = np.asarray(gu(pts))
    stress = np.asarray(sigma(pts)).reshape(-1, 2, 2)
    # the contact pressure: minus the normal stress on the current surface; at these strains its normal is within
    # a few degrees of the reference one, and on the axis (the peak) the two coincide
    pressure = -np.einsum("ik,kij,jk->k", n, stress, n)
    tangent = np.array([n[1], -n[0]])  # away from the axis
    along = np.einsum("ik,ki->k", tangent, disp)
    normal = np.einsum("ik,ki->k", n, disp)
    current_r = r0 + (disp[:, 0] if exact else 0.0)
    radius = _contact_edge(setup, model, current_r, r0, z0, disp, value, pressure)
    strain = value / sum(b.thickness for b in setup.layers.values())
    J1 = (Det(_F(gu)) - 1) if model in FINITE else Trace(_strain(gu))
    volume = Integrate(2 * math.pi * x * mesh.MaterialCF({s_: 1.0 for s_ in setup.layers}), mesh)
    rms = math.sqrt(abs(Integrate(2 * math.pi * x * J1 * J1, mesh, order=6)) / volume)
    return {"force_contact": float(force_contact), "contact_radius": radius, "peak_pressure": float(pressure[0]),
            "incompressibility": rms / strain,
            "surface": {"s": s.tolist(), "r": r0.tolist(), "u_r": disp[:, 0].tolist(), "u_z": disp[:, 1].tolist(),
                        "along": along.tolist(), "normal": normal.tolist(), "pressure": pressure.tolist()}}


def _normal_numpy(body, side, r, z):
    up = _up(side)
    if math.isinf(body.radius):
        return np.stack([np.zeros_like(r), up * np.ones_like(r)])
    d = np.stack([r, z + up * body.radius])
    return (1.0 if body.radius > 0 else -1.0) * d / np.linalg.norm(d, axis=0)


def _contact_edge(setup, model, current_r, r0, z0, disp, value, pressure):
    """Where the contact pressure falls to zero along the surface, interpolated between samples; in the current
    configuration for N and N', the reference one for L and L0."""
    positive = pressure > 1e-6 * max(pressure[0], 1e-300)
    if positive.all():
        raise ConvergenceError("the contact zone reaches the end of the sampled surface: widen it", [])
    last = int(np.argmin(positive)) - 1
    if last < 0:
        return 0.0
    p0, p1 = pressure[last], pressure[last + 1]
    f = p0 / (p0 - p1)
    return float(current_r[last] + f * (current_r[last + 1] - current_r[last]))


def pressure_loaded(body: Body, pressure, extent: float, level: int = 2, model: str = "linear",
                    samples: int = 400) -> dict:
    """One layer on its bone loaded on its surface by a prescribed normal pressure ``pressure(s)`` (a function of the
    arc length from the axis, vanishing beyond ``extent``): the surface displacement, for checking the thin-layer
    relations ``EqForW``, ``EqForU`` in either reading (along the bone or horizontal/vertical). Returns the surface
    samples as :func:`solve`'s ``surface``."""
    setup = Setup(lower=body, upper=Body(math.inf), approaches=(1.0,), level=level)
    mesh = mesh_for(setup, a_max=extent / 1.25 * 1.0)
    V = VectorH1(mesh, order=2, dirichletx="axis|bone_lower", dirichlety="bone_lower")
    fes = V * H1(mesh, order=1)
    (u, p), (v, q) = fes.TnT()
    X = CF((x, y))
    n = _normal(body, "lower", X)
    if math.isinf(body.radius):
        arc = x
    else:
        from ngsolve import atan2

        arc = abs(body.radius) * atan2(x, y + body.radius)
    P = pressure(arc)
    a = BilinearForm(fes, symmetric=True)
    a += Variation(2 * math.pi * x * _energy(model, u, p, body.shear_modulus) * dx)
    a += Variation(2 * math.pi * x * P * InnerProduct(u, n) * ds("surface_lower"))
    gfu = GridFunction(fes)
    res, du = gfu.vec.CreateVector(), gfu.vec.CreateVector()
    for _ in range(3):
        a.AssembleLinearization(gfu.vec)
        a.Apply(gfu.vec, res)
        du.data = a.mat.Inverse(fes.FreeDofs(), inverse="umfpack") * res
        gfu.vec.data -= du
    gu = gfu.components[0]
    r0, z0, s = _surface_points(setup, samples, extent * 1.2, extent / 1.25)
    nn = _normal_numpy(body, "lower", r0, z0)
    pts = mesh(r0 - 1e-6 * body.thickness * nn[0], z0 - 1e-6 * body.thickness * nn[1])
    disp = np.asarray(gu(pts))
    tangent = np.array([nn[1], -nn[0]])
    return {"s": s, "r": r0, "u_r": disp[:, 0], "u_z": disp[:, 1], "along": np.einsum("ik,ki->k", tangent, disp),
            "normal": np.einsum("ik,ki->k", nn, disp)}
