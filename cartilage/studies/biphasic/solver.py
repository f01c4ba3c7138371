"""The linear biphasic finite-element peer (NGSolve): axisymmetric, small strain, incompressible constituents.

Unknowns, in the meridian plane (r, z): the solid displacement u = (u_r, u_z), P2, and the fluid pressure p, P1
(Taylor-Hood). The equations are

    div(sigma_s(u) - p I) = 0,   sigma_s = lambda_s tr(eps) I + 2 mu_s eps   (H_A = lambda_s + 2 mu_s),
    div(du/dt) = div(k grad p)                                               (mixture mass, Darcy),

with the axisymmetric strain (the hoop strain u_r / r) and the measure r dr dz (the factor 2 pi is dropped from
every integral and put back in forces). Time: the mass equation is discretised by backward Euler (first order),
``div(u_{n+1} - u_n) / dt - div(k grad p_{n+1}) = 0``, or by variable-step BDF2 (second order;
``div(c0 u_{n+1} - c1 u_n + c2 u_{n-1}) / dt``, ``w = dt_n / dt_{n-1}``, ``c0 = (1 + 2w)/(1 + w)``,
``c1 = 1 + w``, ``c2 = w^2 / (1 + w)``; its first step is backward Euler). A step load is applied at t = 0+ by a
step of length 0 (the undrained, incompressible response: div u = div u_n), then the steps grow geometrically from
``first``. Each time step is a symmetric saddle-point system, the stationarity of

    W = 1/2 eps:C:eps - p div(u - u*) - (dt*/2) k |grad p|^2  (+ contact, + drainage penalty)

with u* and dt* from the scheme; solved by UMFPACK.

Units: the thickness h, the modulus (H_A for the column, mu_s for the contact case) and k are 1; time is then in
units of h^2 / (modulus k).

Two problems: :func:`confined` (confined compression of a column: creep under a step stress, relaxation under a
ramp or step displacement; compared with :mod:`.exact`) and :func:`contact` (one layer on a rigid impermeable flat
base under a rigid, impermeable, frictionless paraboloid pressed by a step force; compared with the thin-layer
zero-order solution).

Contact (:func:`contact`): force control. The rigid body's approach delta is one more unknown (a NumberSpace) with
the work ``-F delta / 2 pi`` in W, so that its equation is the equilibrium ``2 pi int k_c <g>_+ r ds = F``. The
penetration of the top surface point at r is ``g = u_z(r) - r^2 / (2R) + delta`` (small-displacement contact: the
vertical displacement at the undeformed radius), the contact pressure ``k_c <g>_+`` (penalty, its kink smoothed over
:data:`SMOOTHING` times the approach; ``k_c`` = ``penalty`` times the layer's stiffness ``mu_s a^2 / h^3``). The
pressure boundary condition on the top switches with the contact state: where the surface is in contact, no flux
(natural); elsewhere free draining p = 0, imposed by a penalty ``beta/2 p^2`` with ``beta = 1e8 k / h``. The switch
is evaluated at each quadrature point of the top boundary from the last iterate's penetration (sharp: open where
g <= 0); each time step iterates the solve and the switch until the open set does not change (a fixed point; at
most ``max_switch`` passes; "settled" allows the samples that flip to span :data:`SETTLED` elements, an edge that
cycles within one element; the number of steps that did not settle is reported).
"""

from __future__ import annotations

import math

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
    BitArray,
    GridFunction,
    IfPos,
    InnerProduct,
    Integrate,
    Mesh,
    NumberSpace,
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
)

__all__ = ["structured_mesh", "graded", "time_grid", "confined", "contact", "SMOOTHING", "DRAIN"]

ngsglobals.msg_level = 0

#: the width of the contact penalty's smoothed kink, over the approach
SMOOTHING = 1e-5
#: the drainage switch has settled when the samples of the top that change state between passes span at most this
#: many elements: the edge's quadrature points can flip back and forth within one element
SETTLED = 0.5
#: the drainage penalty beta, times k / h
DRAIN = 1e8


def graded(n: int, length: float, power: float = 2.0):
    """n + 1 stations on [0, length], denser towards ``length`` (spacing ~ length / n^power there)."""
    xi = np.linspace(0.0, 1.0, n + 1)
    return length * (1.0 - (1.0 - xi) ** power)


def structured_mesh(r_stations, z_stations):
    """Triangles on the tensor grid of the stations; boundaries ``bottom``, ``top``, ``axis`` (r = r_stations[0]),
    ``side`` (the largest r)."""
    m = NetgenMesh(dim=2)
    m.Add(FaceDescriptor(surfnr=1, domin=1, bc=1))
    m.SetMaterial(1, "layer")
    r_st, z_st = np.asarray(r_stations, float), np.asarray(z_stations, float)
    ids = [[m.Add(MeshPoint(Pnt(float(r), float(z), 0.0))) for z in z_st] for r in r_st]
    for i in range(r_st.size - 1):
        for j in range(z_st.size - 1):
            p00, p10, p01, p11 = ids[i][j], ids[i + 1][j], ids[i][j + 1], ids[i + 1][j + 1]
            m.Add(Element2D(1, [p00, p10, p11]))
            m.Add(Element2D(1, [p00, p11, p01]))
    names = ("bottom", "top", "axis", "side")
    for i in range(r_st.size - 1):
        m.Add(Element1D([ids[i][0], ids[i + 1][0]], index=1))
        m.Add(Element1D([ids[i][-1], ids[i + 1][-1]], index=2))
    for j in range(z_st.size - 1):
        m.Add(Element1D([ids[0][j], ids[0][j + 1]], index=3))
        m.Add(Element1D([ids[-1][j], ids[-1][j + 1]], index=4))
    for k, name in enumerate(names):
        m.SetBCName(k, name)
    return Mesh(m)


def time_grid(first: float, last: float, steps: int, extra=()):
    """0, then ``steps`` geometrically graded times from ``first`` to ``last``, with ``extra`` times added."""
    grid = np.concatenate(([0.0], np.geomspace(first, last, steps), np.asarray(extra, float)))
    return np.unique(grid)


def _strain(u, c=1.0):
    """The axisymmetric strain of u in (r, z); ``c`` = dz-derivative over the mesh's second coordinate's (a layer
    mapped onto a strip, :mod:`.two_layer`; 1 on the physical mesh)."""
    g = grad(u)
    e = 0.5 * (c * g[0, 1] + g[1, 0])
    return CF((g[0, 0], e, 0, e, c * g[1, 1], 0, 0, 0, u[0] / x), dims=(3, 3))


def _div(u, c=1.0):
    g = grad(u)
    return g[0, 0] + c * g[1, 1] + u[0] / x


def _energy(u, lam, mu, c=1.0):
    e = _strain(u, c)
    return 0.5 * lam * Trace(e) ** 2 + mu * InnerProduct(e, e)


class _Scheme:
    """The time discretisation: u* (a GridFunction of the displacement space) and dt* for each step."""

    def __init__(self, name, gu):
        if name not in ("be", "bdf2"):
            raise ValueError(f"scheme = {name!r} is not 'be' or 'bdf2'")
        self.name, self.previous_dt = name, None
        self.u_n = GridFunction(gu.space)
        self.u_nm1 = GridFunction(gu.space)
        self.star = GridFunction(gu.space)

    def prepare(self, gu, dt):
        """Before the step of length dt from the state gu: set u* and return dt*."""
        if self.name == "be" or self.previous_dt in (None, 0.0) or dt == 0.0:
            self.star.vec.data = gu.vec
            out = dt
        else:
            w = dt / self.previous_dt
            c0, c1, c2 = (1 + 2 * w) / (1 + w), 1 + w, w * w / (1 + w)
            self.star.vec.data = (c1 / c0) * gu.vec - (c2 / c0) * self.u_nm1.vec
            out = dt / c0
        self.u_nm1.vec.data = gu.vec
        self.previous_dt = dt
        return out


def confined(kind: str, times, nz: int = 16, power: float = 2.0, steps: int = 60, first: float = 1e-5,
             scheme: str = "be", t0: float = 0.0, lam: float = 0.0, width: float = 0.1) -> dict:
    """Confined compression of a column of height 1 and radius ``width`` (H_A = lam + 2 mu = 1, k = 1).

    ``kind="creep"``: step stress 1 on the top; returns the top displacement over its equilibrium 1 (``fe``) at
    ``times``. ``kind="relaxation"``: the top displaced by -u0 f(t), u0 = 1, f a ramp to 1 at ``t0`` (0: a step);
    returns the top stress over H_A u0 / h. The column: 2 elements across, ``nz`` through the height graded towards
    the top (``graded``); time: ``steps`` graded steps from ``first`` to max(times), plus ``times`` and t0, values
    interpolated linearly on the step grid for times not on it (they are all on it). Side: u_r = 0, no flux; base:
    u = 0, no flux; top: p = 0."""
    if kind not in ("creep", "relaxation"):
        raise ValueError(f"kind = {kind!r} is not 'creep' or 'relaxation'")
    mu = 0.5 * (1.0 - lam)
    times = np.asarray(times, float)
    mesh = structured_mesh(np.linspace(0.0, width, 3), graded(nz, 1.0, power))
    top_y = "|top" if kind == "relaxation" else ""
    V = VectorH1(mesh, order=2, dirichletx="axis|side|bottom" + ("|top" if kind == "relaxation" else ""),
                 dirichlety="bottom" + top_y)
    Q = H1(mesh, order=1, dirichlet="top")
    fes = V * Q
    (u, p), (v, q) = fes.TnT()
    gfu = GridFunction(fes)
    gu, gp = gfu.components
    sch = _Scheme(scheme, gu)
    dts = Parameter(0.0)
    a = BilinearForm(fes, symmetric=True)
    a += Variation((_energy(u, lam, mu) - p * (_div(u) - _div(sch.star)) - 0.5 * dts * InnerProduct(grad(p), grad(p)))
                   * x * dx)
    load = Parameter(0.0)
    if kind == "creep":
        a += Variation(load * u[1] * x * ds("top"))  # the work of the step stress 1 downwards
    top = GridFunction(fes)
    top.components[0].Set(CF((0, 1)), definedon=mesh.Boundaries("top"))
    area = width**2 / 2.0
    grid = time_grid(first, times.max(), steps, np.concatenate((times, [t0] if t0 > 0 else [])))
    res, du = gfu.vec.CreateVector(), gfu.vec.CreateVector()
    free = fes.FreeDofs()
    values = []
    previous = 0.0
    for i, t in enumerate(grid):
        dt = 0.0 if i == 0 else t - previous
        if i == 1 and t == previous:
            continue
        dts.Set(sch.prepare(gu, dt))
        if kind == "creep":
            load.Set(1.0)
        else:
            f = 1.0 if t0 == 0 else min(t / t0, 1.0)
            if i == 0 and t0 > 0:
                f = 0.0
            gu.Set(CF((0, -f)), definedon=mesh.Boundaries("top"))
        a.AssembleLinearization(gfu.vec)
        a.Apply(gfu.vec, res)
        du.data = a.mat.Inverse(free, inverse="umfpack") * res
        gfu.vec.data -= du
        if kind == "creep":
            values.append(-Integrate(gu[1] * x, mesh, BND, definedon=mesh.Boundaries("top")) / area)
        else:
            a.Apply(gfu.vec, res)
            values.append(-InnerProduct(res, top.vec) / area)
        previous = t
    grid = grid[: len(values)] if len(values) == len(grid) else np.delete(grid, 1)
    return {"t": times, "fe": np.interp(times, grid, np.asarray(values)), "dofs": fes.ndof, "steps": len(grid) - 1}


def _positive(g, width):
    return 0.5 * (g + sqrt(g * g + width * width))


def contact(h_over_a: float, times, R: float | None = None, strain: float = 0.02, lam: float = 0.0,
            level: int = 1, steps: int = 40, first: float = 1e-4, scheme: str = "be", penalty: float = 300.0,
            outer: float = 3.0, smoothing: float = SMOOTHING, max_switch: int = 6, progress=None,
            nz: int | None = None, nr: int | None = None, drain: str = "quadrature", drain_penalty: float = DRAIN,
            edge_refine: float = 1.0, drain_top: bool = True) -> dict:
    """One biphasic layer (h = 1, mu_s = 1, k = 1, lambda_s = ``lam``) bonded to a rigid impermeable flat base,
    pressed by a rigid impermeable frictionless paraboloid z = r^2 / (2R) with a step force F at t = 0 (module
    docstring). F and R are chosen so that the thin-layer zero-order contact radius at t = 0+ is ``a0 = 1 /
    h_over_a`` and its approach ``strain * h``: ``R = a0^2 / (4 strain)``, ``F = pi mu_s a0^6 / (32 R h^3)``
    (``b0^6 = 48 K F / (pi A m)``, A = 1/(2R), m = 3 mu_s / h^3; approach a0^2 / (4R)). ``times`` in units of
    h^2 / (mu_s k); the layer reaches radius ``outer`` times the largest thin-layer contact radius at max(times).

    Mesh: ``4 * 2^level`` elements through the thickness (graded, twice as fine at the top), ``30 * 2^level``
    across 1.3 times the largest zone, then growing by 12 % to the outer radius. Returns, at ``times``: the approach
    ``delta``, the contact radius ``a`` (where the contact pressure vanishes, interpolated along the top), the
    centre's contact pressure ``p0``, the force check, and the solver's counts.
    """
    a0 = 1.0 / h_over_a
    if R is None:
        R = a0**2 / (4.0 * strain)
    F = math.pi * a0**6 / (32.0 * R)
    times = np.asarray(times, float)
    chi = 3.0  # 3 mu_s k / h^2
    a_max = a0 * (1.0 + chi * times.max()) ** (1.0 / 6.0)
    if drain not in ("quadrature", "node"):
        raise ValueError(f"drain = {drain!r} is not 'quadrature' or 'node'")
    n_fine = int(nr if nr is not None else 30 * 2**level)
    r_st = list(np.linspace(0.0, 1.3 * a_max, n_fine + 1))
    if edge_refine > 1.0:  # the band 0.6 a0 .. 1.3 a_max (where the edge travels) edge_refine times finer
        coarse = np.linspace(0.0, 0.6 * a0, max(2, int(round(n_fine * 0.6 * a0 / (1.3 * a_max)))) + 1)
        n_band = int(round(edge_refine * n_fine * (1.3 * a_max - 0.6 * a0) / (1.3 * a_max)))
        r_st = list(np.concatenate((coarse, np.linspace(0.6 * a0, 1.3 * a_max, n_band + 1)[1:])))
    step = r_st[-1] - r_st[-2] if edge_refine > 1.0 else r_st[1]
    while r_st[-1] < outer * a_max:
        step *= 1.12
        r_st.append(r_st[-1] + step)
    nz = int(nz if nz is not None else 4 * 2**level)
    mesh = structured_mesh(np.array(r_st), -1.0 + graded(nz, 1.0, 1.5))
    mu = 1.0
    V = VectorH1(mesh, order=2, dirichletx="axis|bottom", dirichlety="bottom")
    Q = H1(mesh, order=1, dirichlet="side")
    N = NumberSpace(mesh)
    fes = V * Q * N
    (u, p, d), _ = fes.TnT()
    gfu = GridFunction(fes)
    gu, gp, gd = gfu.components
    sch = _Scheme(scheme, gu)
    dts = Parameter(0.0)
    delta0 = a0**2 / (4 * R)
    k_c = penalty * mu * a0**2  # h = 1
    width = smoothing * delta0
    # the drainage switch: a CoefficientFunction of the last iterate's penetration (1 open, 0 in contact)
    last = GridFunction(fes)
    lu, _, ld = last.components
    g_last = lu[1] - x * x / (2 * R) + ld
    switch = IfPos(g_last, 0.0, 1.0)
    g = u[1] - x * x / (2 * R) + d
    a = BilinearForm(fes, symmetric=True)
    a += Variation((_energy(u, lam, mu) - p * (_div(u) - _div(sch.star)) - 0.5 * dts * InnerProduct(grad(p), grad(p)))
                   * x * dx)
    on = Parameter(0.0)  # 0 at the undrained instant t = 0+ (p is then only the multiplier of div u = 0)
    beta = drain_penalty if drain == "quadrature" else 0.0
    a += Variation((0.5 * k_c * _positive(g, width) ** 2 + 0.5 * on * beta * switch * p * p) * x * ds("top"))
    a += Variation(-F / (2 * math.pi) * d / (0.5 * max(r_st) ** 2) * x * ds("top"))  # int x ds(top) = r_max^2/2
    grid = time_grid(first, times.max(), steps, times)
    res, du = gfu.vec.CreateVector(), gfu.vec.CreateVector()
    free0 = fes.FreeDofs()
    free = free0
    # the top's pressure dofs (P1: one per vertex) and their radii, for drain = "node"
    top_v = sorted({v.nr for el in mesh.Elements(BND) if el.mat == "top" for v in el.vertices})
    top_r = np.array([mesh.vertices[v].point[0] for v in top_v])
    top_dofs = [V.ndof + v for v in top_v]
    top_pts = mesh(np.maximum(top_r, 1e-9), np.zeros_like(top_r))
    rs = np.linspace(0.0, 1.25 * a_max, 1001)
    element = min(np.diff(r_st)[: n_fine])
    pts = mesh(np.maximum(rs, 1e-9), np.zeros_like(rs))
    out = {k: [] for k in ("t", "delta", "a", "p0", "force", "switch_passes", "unsettled", "newton")}
    gd.Set(delta0)  # a start inside the thin-layer contact zone
    previous = 0.0
    unsettled = 0
    for i, t in enumerate(grid):
        dt = 0.0 if i == 0 else t - previous
        dts.Set(sch.prepare(gu, dt))
        on.Set(0.0 if (i == 0 or not drain_top) else 1.0)  # drain_top=False: the whole top impermeable
        passes, newton = 0, 0
        last.vec.data = gfu.vec
        state = np.asarray(g_last(pts)).ravel() > 0
        node_state = np.asarray(g_last(top_pts)).ravel() > 0
        settled = False
        for passes in range(1, max_switch + 1):  # noqa: B007 (passes is reported)
            if drain == "node" and i > 0 and drain_top:  # p = 0 at the top's vertices out of contact (Dirichlet)
                free = BitArray(free0)
                for dof, closed in zip(top_dofs, node_state, strict=True):
                    if not closed:
                        free.Clear(dof)
                        gfu.vec[dof] = 0.0
            for _ in range(30):
                a.AssembleLinearization(gfu.vec)
                a.Apply(gfu.vec, res)
                du.data = a.mat.Inverse(free, inverse="umfpack") * res
                gfu.vec.data -= du
                newton += 1
                size = math.sqrt(abs(InnerProduct(du, res)))
                if size < 1e-10 * math.sqrt(F * delta0):
                    break
            last.vec.data = gfu.vec
            new = np.asarray(g_last(pts)).ravel() > 0
            changed = np.flatnonzero(new != state)
            if drain == "node":
                new_nodes = np.asarray(g_last(top_pts)).ravel() > 0
                if i == 0 or np.array_equal(new_nodes, node_state):
                    settled = True
                    break
                node_state = new_nodes
            elif changed.size == 0 or rs[changed[-1]] - rs[changed[0]] <= SETTLED * element:
                settled = True
                break
            state = new
        if not settled:
            unsettled += 1
        previous = t
        pen = np.asarray(g_last(pts)).ravel()
        pressure = k_c * 0.5 * (pen + np.sqrt(pen * pen + width * width))
        inside = pressure > 1e-3 * pressure[0]
        j = int(np.argmin(inside)) - 1
        f = pressure[j] / (pressure[j] - pressure[j + 1]) if j >= 0 else 0.0
        radius = rs[j] + f * (rs[j + 1] - rs[j]) if j >= 0 else 0.0
        # the equilibrium by a finer quadrature than the solver's (order 8): its departure from 1 is the quadrature's
        gl = lu[1] - x * x / (2 * R) + ld
        force = 2 * math.pi * Integrate(k_c * _positive(gl, width) * 0.5 * (1 + gl / sqrt(gl * gl + width * width)) * x,
                                        mesh, BND, definedon=mesh.Boundaries("top"), order=8)
        for key, value in (("t", t), ("delta", float(gd.vec[0])), ("a", radius), ("p0", pressure[0]),
                           ("force", force / F), ("switch_passes", passes), ("newton", newton)):
            out[key].append(value)
        if progress:
            progress(f"t = {t:.4g}: delta {gd.vec[0]:.5g}, a {radius:.4g}, p0 {pressure[0]:.4g}, passes {passes}")
    keep = np.searchsorted(np.asarray(out["t"]), times)
    result = {key: np.asarray(value)[keep] for key, value in out.items() if key not in ("unsettled",)}
    result.update({"F": F, "R": R, "a0": a0, "delta0": delta0, "unsettled": unsettled, "dofs": fes.ndof,
                   "elements": mesh.ne, "penalty_stiffness": k_c, "history": {k: np.asarray(v) for k, v in out.items()
                                                                             if k != "unsettled"}})
    return result
