"""Exact solutions of one-dimensional confined compression of a linear biphasic column (no NGSolve needed).

A column of height h in a rigid, impermeable confining chamber on a bonded impermeable base, free draining
(p = 0) at the top z = h. With intrinsically incompressible constituents the mixture's total flux vanishes at the
base and is divergence-free, so ``du/dt = k dp/dz`` everywhere, and with the momentum balance
``H_A d2u/dz2 = dp/dz`` the solid displacement obeys the diffusion equation

    du/dt = H_A k d2u/dz2,   u(0, t) = 0,   u(z, 0) = 0,

with, at the top, ``H_A du/dz = -sigma0`` (creep under a step stress; p = 0 there) or ``u = -u0 f(t)``
(relaxation under a prescribed displacement). Time is in units of ``tau = h^2 / (H_A k)`` throughout.

* creep: the top displacement over its equilibrium ``sigma0 h / H_A`` is
  ``U(t) = 1 - sum_{n>=0} 8 / ((2n+1)^2 pi^2) exp(-(2n+1)^2 pi^2 t / (4 tau))`` (Neumann top, Dirichlet base:
  eigenfunctions sin((2n+1) pi z / 2h));
* relaxation after a step displacement: the top stress over ``H_A u0 / h`` is
  ``S(t) = 1 + 2 sum_{n>=1} exp(-n^2 pi^2 t / tau)`` (Dirichlet at both ends: u = -u0 [z/h + sum 2 (-1)^n /
  (n pi) sin(n pi z / h) e^{-n^2 pi^2 t/tau}], differentiated at z = h);
* relaxation after a ramp to u0 in time t0, then held (Mow, Kuei, Lai and Armstrong 1980, J. Biomech. Eng. 102:
  73-84, their eq. for the confined-compression ramp test): the superposition ``int_0^t S(t - s) f'(s) ds`` of the
  step response, ``R(t) = [t + 2 tau sum (1 - e^{-n^2 pi^2 t/tau}) / (n^2 pi^2)] / t0`` for t <= t0 and
  ``R(t) = 1 + 2 tau sum (e^{-n^2 pi^2 (t - t0)/tau} - e^{-n^2 pi^2 t/tau}) / (n^2 pi^2 t0)`` after
  (the peak at t0 is ``1 + tau/(3 t0)`` for t0 >> tau, since sum 1/n^2 = pi^2/6).

:func:`finite_difference` solves the same diffusion problem independently (second-order finite differences in z,
Crank-Nicolson after backward-Euler start-up steps, graded time steps), for the tests.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["creep", "step_relaxation", "ramp_relaxation", "finite_difference", "TERMS"]

#: terms of the series: at t/tau = 1e-6 the creep series' first omitted term is exp(-(2N+1)^2 pi^2 1e-6 / 4)
#: ~ e^-40 for N = 2000; the relaxation series converge like the creep one
TERMS = 4000


def creep(t_over_tau, terms: int = TERMS):
    """Top displacement over its equilibrium value, confined compression creep under a step stress."""
    t = np.atleast_1d(np.asarray(t_over_tau, dtype=float))
    n = 2 * np.arange(terms) + 1.0
    lam = n**2 * math.pi**2 / 4.0
    out = 1.0 - np.sum(8.0 / (n**2 * math.pi**2) * np.exp(-np.outer(t, lam)), axis=1)
    out[t <= 0] = 0.0
    return out if np.ndim(t_over_tau) else float(out[0])


def step_relaxation(t_over_tau, terms: int = TERMS):
    """Top stress over H_A u0 / h after a step displacement u0 at t = 0 (infinite at t = 0)."""
    t = np.atleast_1d(np.asarray(t_over_tau, dtype=float))
    lam = (np.arange(1, terms + 1) * math.pi) ** 2
    out = 1.0 + 2.0 * np.sum(np.exp(-np.outer(t, lam)), axis=1)
    return out if np.ndim(t_over_tau) else float(out[0])


def ramp_relaxation(t_over_tau, t0_over_tau: float, terms: int = TERMS):
    """Top stress over H_A u0 / h under a ramp displacement to u0 in time t0, then held (module docstring)."""
    t = np.atleast_1d(np.asarray(t_over_tau, dtype=float))
    t0 = float(t0_over_tau)
    lam = (np.arange(1, terms + 1) * math.pi) ** 2
    ramp = np.minimum(t, t0)
    # sum (1 - e^{-lam t}) / lam for t <= t0, and (e^{-lam (t - t0)} - e^{-lam t}) / lam after
    late = np.exp(-np.outer(np.maximum(t - t0, 0.0), lam)) * (t > t0)[:, None] + (t <= t0)[:, None]
    series = np.sum((late - np.exp(-np.outer(np.maximum(t, 0.0), lam))) / lam, axis=1)
    out = (ramp + 2.0 * series) / t0
    out[t <= 0] = 0.0
    return out if np.ndim(t_over_tau) else float(out[0])


def finite_difference(kind: str, times, nz: int = 400, steps: int = 4000, t0: float = 0.0, first: float = 1e-7):
    """The same diffusion problem by finite differences (units h = H_A = k = 1): top displacement over sigma0 h /
    H_A ("creep") or top stress over H_A u0 / h ("relaxation", ramp time t0; t0 = 0 a step) at ``times``.

    Nodes z_j = j / nz; the Neumann top by a ghost node; the top stress by the one-sided second-order difference.
    Time: ``steps`` geometrically graded steps from ``first`` to max(times) (plus t0), two backward-Euler steps
    then Crank-Nicolson; the values at ``times`` are interpolated linearly between steps (the grading keeps the
    interpolation error below the tests' tolerance)."""
    from scipy.sparse import diags, identity
    from scipy.sparse.linalg import splu

    times = np.asarray(times, dtype=float)
    top = float(times.max())
    grid = np.concatenate(([0.0], np.geomspace(first, top, steps)))
    if t0 > 0:
        grid = np.unique(np.concatenate((grid, [t0])))
    dz = 1.0 / nz
    # unknowns u_1..u_nz (u_0 = 0); creep: all nz unknowns, ghost u_{nz+1} = u_{nz-1} - 2 dz (du/dz = -1 at top)
    # relaxation: u_1..u_{nz-1}, u_nz prescribed = -f(t)
    m = nz if kind == "creep" else nz - 1
    main = -2.0 * np.ones(m)
    lower = np.ones(m - 1)
    upper = np.ones(m - 1)
    if kind == "creep":
        lower[-1] = 2.0  # the ghost node: (2 u_{nz-1} - 2 u_nz - 2 dz) / dz^2
    L = diags([lower, main, upper], [-1, 0, 1], format="csc") / dz**2

    def forcing(t):
        b = np.zeros(m)
        if kind == "creep":
            b[-1] = -2.0 / dz
        else:
            f = 1.0 if t0 == 0 else min(t / t0, 1.0)
            b[-1] = -f / dz**2
        return b

    def output(u, t):
        if kind == "creep":
            return -u[-1]
        f = 1.0 if t0 == 0 else min(t / t0, 1.0)
        ut = -f
        return -(3 * ut - 4 * u[-1] + u[-2]) / (2 * dz)  # -(du/dz at the top) over u0/h

    eye = identity(m, format="csc")
    u = np.zeros(m)
    values = [output(u, 0.0)] if kind == "creep" else [0.0]
    for i in range(1, grid.size):
        dt = grid[i] - grid[i - 1]
        if i <= 2:
            u = splu((eye - dt * L).tocsc()).solve(u + dt * forcing(grid[i]))
        else:
            rhs = u + 0.5 * dt * (L @ u + forcing(grid[i - 1]) + forcing(grid[i]))
            u = splu((eye - 0.5 * dt * L).tocsc()).solve(rhs)
        values.append(output(u, grid[i]))
    return np.interp(times, grid, np.asarray(values))
