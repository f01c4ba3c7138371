"""Two biphasic layers in contact (NGSolve): each bonded to its own rigid impermeable bone, pressed together by a
force, frictionless, the contact zone found at every step; the pressure and the flux continuous between the layers
where they touch, and the surfaces free-draining (or sealed) where they do not.

The same mixture equations and time schemes as :mod:`.solver` (its docstring), for two layers at once on one mesh:
both layers are mapped onto the parameter strip (r, s), 0 <= s <= 1, with s = 0 their common contact surface and
s = 1 their bones. Layer 1 (below, thickness h1) is z = -h1 s, layer 2 (above, h2) is z = h2 s. On the strip
d/dz = c_n d/ds with c_1 = -1/h1, c_2 = 1/h2, and dz = h_n ds. Both layers' unknowns live on the same strip,
so the contact surface is one boundary on which both traces are at hand and the point that touches r is the point
at r of the other layer (small-displacement contact, as in :mod:`.solver`). The bones' curvature enters, as in
the thin-layer model, only through the initial gap r^2/(2R), 1/R = 1/R_1 + 1/R_2; the layers themselves are
flat (their curvature is h/R, below 2e-3 in every stored run).

Contact: the bones are fixed and the approach d is a NumberSpace unknown with the work -F(t) d / (2 pi); the
overlap is ``g = u1_z - u2_z - r^2/(2R) + d``, the contact pressure the penalty ``k_c <g>_+`` (its kink smoothed
as in :mod:`.solver`). The fluid: where g > 0 (contact) the two layers' surface pressures are tied by a large
interface conductance (``-dt*/2 beta (p1 - p2)^2`` in W: continuity of pressure, and of the flux, which leaves
one layer into the other); elsewhere each surface drains to p = 0 through the same conductance
(``-dt*/2 beta p_n^2``), or, with ``drain=False``, is sealed. The switch between the two is evaluated at the
quadrature points from the last iterate and iterated to a fixed point, as in :mod:`.solver`.

Load: a step force F at t = 0 (the undrained instant first) or, with ``ramp`` > 0, F t / ramp up to t = ramp and
then held (no undrained instant: the load starts at zero).

Units: layer 1 has h = mu_s = k = 1 (lambda_s given); layer 2 is given in these units.
"""

from __future__ import annotations

import math

import numpy as np

from .. import require

require("ngsolve", __name__)

# ruff: noqa: E402 (NGSolve is imported once it is known to be there)
from ngsolve import (
    BND,
    CF,
    H1,
    BilinearForm,
    GridFunction,
    IfPos,
    InnerProduct,
    Integrate,
    NumberSpace,
    Parameter,
    Variation,
    VectorH1,
    ds,
    dx,
    grad,
    sqrt,
    x,
)

from .scales import zero_order
from .solver import DRAIN, SETTLED, SMOOTHING, _div, _energy, _positive, _Scheme, graded, structured_mesh, time_grid

__all__ = ["two_layers"]


def _layer(u, p, star, dts, c, h, mu, lam, k):
    gp = CF((grad(p)[0], c * grad(p)[1]))
    return (_energy(u, lam, mu, c) - p * (_div(u, c) - _div(star, c))
            - 0.5 * dts * k * InnerProduct(gp, gp)) * h * x * dx


def two_layers(h_over_a: float, times, layer2=(1.0, 1.0, 1.0), strain: float = 0.02, lam: float = 0.0,
               nz: int = 4, nr: int = 120, steps: int = 24, first: float = 1e-4, scheme: str = "be",
               penalty: float = 300.0, outer: float = 3.0, max_switch: int = 10, drain: bool = True,
               ramp: float = 0.0, conductance: float = DRAIN, profile_points: int = 101, progress=None) -> dict:
    """Two layers, layer 1 (h = mu_s = k = 1) and ``layer2 = (h2, mu2, k2)``, pressed by a force F chosen by
    :func:`zero_order` (zero-order radius 1/h_over_a at t = 0+, approach ``strain (h1 + h2)``); ``times`` in
    units of h1^2 / (mu1 k1). Mesh: ``nz`` elements through each layer (graded towards the contact surface), ``nr``
    across 1.3 times the largest zero-order radius at max(times), then growing by 12 % to ``outer`` times it.

    Returns at ``times``: the approach ``delta``, the contact radius ``a``, the centre contact pressure ``p0``, the
    contact pressure ``profile`` on ``r_profile`` (0 .. 1.25 a_max), the force check, the counts and the history of
    every step."""
    z0 = zero_order(layer2, h_over_a, strain)
    F, R, a0, delta0 = z0["F"], z0["R"], z0["a0"], z0["delta0"]
    h2, mu2, k2 = (float(v) for v in layer2)
    times = np.asarray(times, float)
    a_max = a0 * (1.0 + z0["chi"] * times.max()) ** (1.0 / 6.0)
    r_st = list(np.linspace(0.0, 1.3 * a_max, nr + 1))
    step = r_st[1]
    while r_st[-1] < outer * a_max:
        step *= 1.12
        r_st.append(r_st[-1] + step)
    s_st = np.sort(1.0 - graded(nz, 1.0, 1.5))  # s = 0 the contact surface (denser), s = 1 the bones
    mesh = structured_mesh(np.array(r_st), s_st)  # boundaries: bottom = the contact surface s = 0, top = the bones
    V = VectorH1(mesh, order=2, dirichletx="axis|top", dirichlety="top")
    Q = H1(mesh, order=1, dirichlet="side")
    fes = V * V * Q * Q * NumberSpace(mesh)
    (u1, u2, p1, p2, d), _ = fes.TnT()
    gfu = GridFunction(fes)
    g1, g2, _, _, gd = gfu.components
    sch1, sch2 = _Scheme(scheme, g1), _Scheme(scheme, g2)
    dts = Parameter(0.0)
    k_c = penalty * z0["m"] / 3.0 * a0**2  # as solver.contact: penalty times the layers' stiffness m a^2 / 3
    width = SMOOTHING * delta0
    last = GridFunction(fes)
    l1, l2, _, _, ld = last.components
    g_last = l1[1] - l2[1] - x * x / (2 * R) + ld
    closed = IfPos(g_last, 1.0, 0.0)
    g = u1[1] - u2[1] - x * x / (2 * R) + d
    force = Parameter(0.0)
    on = Parameter(0.0)
    beta = conductance
    a = BilinearForm(fes, symmetric=True)
    a += Variation(_layer(u1, p1, sch1.star, dts, -1.0, 1.0, 1.0, lam, 1.0))
    a += Variation(_layer(u2, p2, sch2.star, dts, 1.0 / h2, h2, mu2, lam * mu2, k2))
    surface = closed * (p1 - p2) ** 2 + (1.0 - closed) * (p1 * p1 + p2 * p2) * (1.0 if drain else 0.0)
    a += Variation((0.5 * k_c * _positive(g, width) ** 2 - 0.5 * on * dts * beta * surface) * x * ds("bottom"))
    a += Variation(-force / (2 * math.pi) * d / (0.5 * max(r_st) ** 2) * x * ds("bottom"))
    grid = time_grid(first, times.max(), steps, np.concatenate((times, [ramp] if ramp > 0 else [])))
    if ramp > 0:
        grid = grid[grid > 0]  # the load starts at zero: no undrained instant
    res, du = gfu.vec.CreateVector(), gfu.vec.CreateVector()
    free = fes.FreeDofs()
    rs = np.linspace(0.0, 1.25 * a_max, 1001)
    pts = mesh(np.maximum(rs, 1e-9), np.zeros_like(rs))
    element = rs[-1] / nr
    out = {k: [] for k in ("t", "delta", "a", "p0", "force", "switch_passes", "newton", "profile")}
    gd.Set(delta0 * (1.0 if ramp == 0 else 0.5 * (grid[0] / ramp) ** (1.0 / 3.0)))
    previous, unsettled = 0.0, 0
    for i, t in enumerate(grid):
        dt = 0.0 if (i == 0 and ramp == 0) else t - previous
        dts.Set(sch1.prepare(g1, dt))
        sch2.prepare(g2, dt)
        on.Set(0.0 if dt == 0 else 1.0)
        force.Set(F * (1.0 if ramp == 0 else min(t / ramp, 1.0)))
        last.vec.data = gfu.vec
        state = np.asarray(g_last(pts)).ravel() > 0
        settled, newton = False, 0
        for passes in range(1, max_switch + 1):  # noqa: B007 (passes is reported)
            for _ in range(30):
                a.AssembleLinearization(gfu.vec)
                a.Apply(gfu.vec, res)
                du.data = a.mat.Inverse(free, inverse="umfpack") * res
                gfu.vec.data -= du
                newton += 1
                if math.sqrt(abs(InnerProduct(du, res))) < 1e-10 * math.sqrt(F * delta0):
                    break
            last.vec.data = gfu.vec
            new = np.asarray(g_last(pts)).ravel() > 0
            changed = np.flatnonzero(new != state)
            if dt == 0 or changed.size == 0 or rs[changed[-1]] - rs[changed[0]] <= SETTLED * element:
                settled = True
                break
            state = new
        unsettled += not settled
        previous = t
        pen = np.asarray(g_last(pts)).ravel()
        pressure = k_c * 0.5 * (pen + np.sqrt(pen * pen + width * width))
        inside = pressure > 1e-3 * pressure[0]
        j = int(np.argmin(inside)) - 1
        radius = rs[j] + pressure[j] / (pressure[j] - pressure[j + 1]) * (rs[j + 1] - rs[j]) if j >= 0 else 0.0
        gl = l1[1] - l2[1] - x * x / (2 * R) + ld
        total = 2 * math.pi * Integrate(k_c * _positive(gl, width) * 0.5 * (1 + gl / sqrt(gl * gl + width * width))
                                        * x, mesh, BND, definedon=mesh.Boundaries("bottom"), order=8)
        for key, value in (("t", t), ("delta", float(gd.vec[0])), ("a", radius), ("p0", pressure[0]),
                           ("force", total / max(force.Get(), 1e-300)), ("switch_passes", passes),
                           ("newton", newton), ("profile", pressure[:: (rs.size - 1) // (profile_points - 1)])):
            out[key].append(value)
        if progress:
            progress(f"t = {t:.4g}: delta {gd.vec[0]:.5g}, a {radius:.4g}, p0 {pressure[0]:.4g}, passes {passes}")
    keep = np.searchsorted(np.asarray(out["t"]), times)
    result = {key: np.asarray(value)[keep] for key, value in out.items()}
    result.update({**z0, "unsettled": unsettled, "dofs": fes.ndof, "elements": mesh.ne, "penalty_stiffness": k_c,
                   "r_profile": rs[:: (rs.size - 1) // (profile_points - 1)],
                   "history": {k: np.asarray(v) for k, v in out.items() if k != "profile"}})
    return result
