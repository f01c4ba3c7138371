"""An independent numerical solution of the full unilateral problem (``EqFP_new``, ``Bound1``, ``Bound2``, ``load``).

Nothing here assumes an ellipse. The contact zone is found as the set where the linear
complementarity conditions hold,

    P >= 0,   g >= 0,   P g = 0,
    g = mu (Psi_1 - delta - eps grad Psi_2 . grad P) - K Delta P,

g being the linearised gap of ``inequality`` (scaled as in ``EqFP_new``): zero where the surfaces touch,
positive elsewhere. Where P > 0 this is ``EqFP_new``; P = 0 and the smoothness of P across the free
boundary give ``Bound1`` and ``Bound2`` (P is C^1 there). The load F(t) fixes delta(t) through
``load``.

Discretisation
--------------
* space: the quarter x1, x2 >= 0 of a rectangle (the problem is even in x1 and in x2), second-order
  central differences for Delta and for grad Psi_2 . grad P, P = 0 on the far edges, symmetry on the
  axes; integrals by the trapezoidal rule;
* time: the memory integral of K (``Operator``) by the trapezoidal rule (second order);
* each time step: a primal-dual active-set (semismooth Newton) iteration for the complementarity
  problem, with the force constraint inside the Newton system (delta is an unknown of the bordered
  linear system), warm-started from the previous step's contact set, and a sparse direct solver.

Finite differences on a uniform grid are the simplest discretisation in which the discrete operator is
an M-matrix (for |eps| small), which is what makes the active-set method converge in a few steps; the
price is a staircase contact set, which the boundary estimate of :meth:`ReferenceSolution.semi_axes`
refines below the grid spacing.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as splinalg

from . import inputs, moments, problem, zero_order
from .errors import ConvergenceError
from .loads import PiecewiseLinearLoad
from .model import ContactModel

__all__ = ["Grid", "ReferenceSolution", "pressure_aspect", "DomainError", "ConvergenceError", "CoarseGridWarning",
           "solve", "default_grid", "memory_estimate"]

#: a contact zone spanning fewer grid nodes than this along an axis triggers a CoarseGridWarning
MIN_NODES_ACROSS = 8


class DomainError(ValueError):
    """The contact zone reached the edge of the computational rectangle."""


class CoarseGridWarning(UserWarning):
    """The grid resolves the contact zone with only a few nodes."""


@dataclass(frozen=True)
class Grid:
    """Nodes ``x1 = i h1`` (i < n1), ``x2 = j h2`` (j < n2) of the quarter rectangle.

    P = 0 at x1 = n1 h1 and at x2 = n2 h2.
    """

    n1: int
    n2: int
    h1: float
    h2: float

    def __post_init__(self) -> None:
        for name in ("n1", "n2"):
            object.__setattr__(self, name, inputs.integer(name, getattr(self, name), 2, 10**8))
        for name in ("h1", "h2"):
            value = inputs.in_range(name, getattr(self, name), 0.0, valid="finite and > 0", open_low=True)
            object.__setattr__(self, name, value)

    @property
    def x1(self):
        return np.arange(self.n1) * self.h1

    @property
    def x2(self):
        return np.arange(self.n2) * self.h2

    @property
    def extent(self):
        return self.n1 * self.h1, self.n2 * self.h2

    def mesh(self):
        return np.meshgrid(self.x1, self.x2, indexing="ij")

    def weights(self):
        """Trapezoidal weights of the integral over the whole plane (four quarters)."""
        w1 = np.full(self.n1, self.h1)
        w1[0] = 0.5 * self.h1
        w2 = np.full(self.n2, self.h2)
        w2[0] = 0.5 * self.h2
        return 4.0 * np.outer(w1, w2).ravel()


def pressure_aspect(P, grid: Grid):
    """``sqrt(iint x2^2 P / iint x1^2 P)`` for pressures P of shape (times, nodes) on the quarter grid.

    A smooth integral, so second-order accurate; for the zero-order solution, where P depends on x
    through x1^2 + beta0^2 x2^2 only, it equals 1 / beta0 exactly. 0 where there is no pressure.
    """
    X1, X2 = grid.mesh()
    w = grid.weights()
    m1 = P @ (w * X1.ravel() ** 2)
    m2 = P @ (w * X2.ravel() ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sqrt(np.where(m1 > 0, m2 / m1, 0.0))


def _operators(grid: Grid, e2: float):
    """Sparse ``Delta`` and ``grad Psi_2 . grad`` on the quarter grid (symmetry on the axes, P = 0 beyond)."""

    def second(n, h):
        main = np.full(n, -2.0)
        upper = np.ones(n - 1)
        upper[0] = 2.0  # reflection at the axis: P_{-1} = P_1
        return sparse.diags([np.ones(n - 1), main, upper], [-1, 0, 1]) / h**2

    def first(n, h, x):
        # 2 x dP/dx, central; zero on the axis where x = 0
        lower = -x[1:] / h
        upper = x[:-1] / h
        return sparse.diags([lower, upper], [-1, 1])

    I1, I2 = sparse.identity(grid.n1), sparse.identity(grid.n2)
    lap = sparse.kron(second(grid.n1, grid.h1), I2) + sparse.kron(I1, second(grid.n2, grid.h2))
    conv = sparse.kron(first(grid.n1, grid.h1, grid.x1), I2) + e2**2 * sparse.kron(I1, first(grid.n2, grid.h2, grid.x2))
    return lap.tocsr(), conv.tocsr()


@dataclass(frozen=True)
class ReferenceSolution:
    """The numerical solution on the quarter grid; arrays indexed by time first.

    ``P``: pressure, shape ``(len(t), n1, n2)``; ``contact``: the contact set (P > 0); ``delta``: the
    approach; ``force``: iint P dx by the trapezoidal rule (equal to F up to the solver's tolerance);
    ``iterations``: active-set iterations per step.
    """

    model: ContactModel
    load: PiecewiseLinearLoad
    t: np.ndarray
    grid: Grid
    delta: np.ndarray
    P: np.ndarray = field(repr=False)
    contact: np.ndarray = field(repr=False)
    force: np.ndarray
    iterations: np.ndarray

    @property
    def peak(self):
        """P at the origin."""
        return self.P[:, 0, 0]

    def _k(self, k):
        """A time index (negative counts from the end)."""
        return inputs.integer("k", k, -self.t.size, self.t.size - 1) % self.t.size

    @property
    def aspect(self):
        """Shape of the pressure distribution at every t (:func:`pressure_aspect`); 1 / beta0 at zero order."""
        return pressure_aspect(self.P.reshape(self.t.size, -1), self.grid)

    @staticmethod
    def _edge(values, h):
        """Free-boundary position along one grid line from its pressure samples, or None if too few.

        Near the free boundary P ~ c d^2 (d the distance to it), so sqrt(P) is linear in d: the boundary
        is where the straight line through sqrt(P) at the second and third contact nodes from the edge
        reaches zero (the outermost contact node, where P is smallest, carries the largest relative
        error and is not used).

        Under creep P = c d^2 + c' d^3 with a c' that is not small (where the zone has just arrived, a part chi (t -
        t_*) / 3 of eta Q^2 is gone), so at eps = 0, t = 2 this edge leaves the area 0.9 % too large on 48 nodes
        (0.19 % on 96, 0.05 % on 160: second order). A quadratic through sqrt(P) at three inner nodes, or one fitted
        to five or six, was tried (issue 25): 0.17 % on 48 nodes, but 0.09 % and 0.08 % on 96 and 160: the discrete
        solution's own bias near the free boundary (the zone too small by about 5e-4 at t = 0 on 160 nodes, where
        sqrt(P) is exactly quadratic) no longer cancels against the line's overshoot; the identity residuals then
        stop falling beyond 80 nodes. The straight line is kept for its clean second order, which the convergence
        checks of the identities and the verification chapters rely on: use 96 nodes or more where the area must be
        right to 0.2 %.
        """
        inside = np.flatnonzero(values > 0)
        if inside.size < 4 or inside[-1] + 1 != inside.size:
            return None
        last = inside[-1]
        r = np.sqrt(values[[last - 2, last - 1]])
        return (last - 1) * h + r[1] * h / (r[0] - r[1])

    def semi_axes(self):
        """Extent of the contact zone along x1 and along x2 at every t, below the grid spacing (:meth:`_edge`)."""
        out = np.zeros((self.t.size, 2))
        for k in range(self.t.size):
            for axis, (h, line) in enumerate([(self.grid.h1, self.P[k, :, 0]), (self.grid.h2, self.P[k, 0, :])]):
                edge = self._edge(line, h)
                out[k, axis] = edge if edge is not None else (np.count_nonzero(line > 0) - 0.5) * h
        return out

    def boundary(self, k):
        """Points of the free boundary in the quarter x1, x2 >= 0 at time index k, ordered by angle.

        Rows (fixed x2) locate it along x1 and columns along x2 (:meth:`_edge`); each line is used
        where it crosses the boundary more steeply than at 45 degrees, which keeps the extrapolation
        along the better-conditioned direction.
        """
        k = self._k(k)
        g, P = self.grid, self.P[k]
        pts = []
        for j in range(g.n2):
            e = self._edge(P[:, j], g.h1)
            if e is not None:
                pts.append((e, g.x2[j], "row"))
        for i in range(g.n1):
            e = self._edge(P[i, :], g.h2)
            if e is not None:
                pts.append((g.x1[i], e, "column"))
        if not pts:
            return np.zeros((0, 2))
        xy = np.array([(a, b) for a, b, _ in pts])
        kind = np.array([c for _, _, c in pts])
        # keep row points below the 45-degree point of the boundary, column points above it
        phi = np.arctan2(xy[:, 1] / g.h2, xy[:, 0] / g.h1)
        rows, cols = kind == "row", kind == "column"
        switch = 0.5 * (phi[rows].max() + phi[cols].min()) if rows.any() and cols.any() else np.pi / 4
        order_keep = (rows & (phi <= switch)) | (cols & (phi > switch))
        xy = xy[order_keep]
        return xy[np.argsort(np.arctan2(xy[:, 1], xy[:, 0]))]

    def zone_area(self, k):
        """Area of the contact zone from :meth:`boundary` (polygon through the axis crossings, four quarters)."""
        k = self._k(k)
        xy = self.boundary(k)
        if xy.size == 0:
            return 0.0
        a1, a2 = self.semi_axes()[k]
        xy = np.vstack(([0.0, 0.0], [a1, 0.0], xy, [0.0, a2]))
        x, y = xy[:, 0], xy[:, 1]
        return 4.0 * 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))

    @property
    def area(self):
        """Contact area at every t, from the sub-grid boundary (:meth:`zone_area`)."""
        return np.array([self.zone_area(k) for k in range(self.t.size)])

    def radius(self, k, phi):
        """Radius of the free boundary in the directions phi (radians, in [0, pi/2]) at time index k.

        Piecewise linear in phi between the points of :meth:`boundary` and the two axis crossings.
        """
        k = self._k(k)
        phi = inputs.real_array("phi", phi)
        if phi.size and (phi.min() < 0 or phi.max() > np.pi / 2):
            bad = phi[(phi < 0) | (phi > np.pi / 2)].ravel()[0]
            inputs.require(False, "phi", float(bad), "in [0, pi/2] (the quarter x1, x2 >= 0)")
        xy = self.boundary(k)
        a1, a2 = self.semi_axes()[k]
        angle = np.concatenate(([0.0], np.arctan2(xy[:, 1], xy[:, 0]), [np.pi / 2]))
        r = np.concatenate(([a1], np.hypot(xy[:, 0], xy[:, 1]), [a2]))
        return np.interp(phi, angle, r)

    def moment(self, k: int, l: int):
        """``A_{k,l}`` (``IntPhi_kl``) over the contact zone at every t (:meth:`moment_at`)."""
        return np.array([self.moment_at(k, l, n) for n in range(self.t.size)])

    def pressure_integral(self, f):
        """``iint f P dx`` at every t for a weight f(x1, x2) even in x1 and in x2: the trapezoidal rule on the grid."""
        X1, X2 = self.grid.mesh()
        return self.integrate(self.P * np.broadcast_to(np.asarray(f(X1, X2), dtype=float), X1.shape))

    def moment_at(self, kk: int, ll: int, k: int, n_phi: int = 720):
        """``A_{kk,ll}`` (``IntPhi_kl``) over the contact zone at time index k, from its sub-grid boundary.

        ``A = 4 int_0^{pi/2} R^{2n+2} / (2n+2) (cos^2 + e1^2 sin^2)^kk (cos^2 + e2^2 sin^2)^ll dphi``
        for the star-shaped zone of radius R(phi), n = kk + ll (midpoint rule in phi).
        """
        kk = inputs.integer("kk", kk, 0, moments.MAX_ORDER)
        ll = inputs.integer("ll", ll, 0, moments.MAX_ORDER - kk)
        n_phi = inputs.integer("n_phi", n_phi, 1, 10**6)
        phi = (np.arange(n_phi) + 0.5) * (0.5 * np.pi / n_phi)
        R = self.radius(k, phi)
        c, s2 = np.cos(phi) ** 2, np.sin(phi) ** 2
        n = kk + ll
        angular = (c + self.model.e1**2 * s2) ** kk * (c + self.model.e2**2 * s2) ** ll
        return 4.0 * np.sum(R ** (2 * n + 2) / (2 * n + 2) * angular) * (0.5 * np.pi / n_phi)

    def integrate(self, f):
        """``iint f dx`` over the plane for f given on the quarter grid, shape (len(t), n1, n2) or (n1, n2)."""
        w = self.grid.weights().reshape(self.grid.n1, self.grid.n2)
        f = inputs.real_array("f", f)
        if f.shape[-2:] != w.shape:
            raise ValueError(f"f must have the grid's shape {w.shape} in its last two axes, got {f.shape}")
        return np.sum(f * w, axis=(-2, -1))

    def full_plane(self, k):
        """Pressure at time index k on the whole rectangle (x1, x2, P), by reflection."""
        q = self.P[self._k(k)]
        P = np.block([[q[:0:-1, :0:-1], q[:0:-1, :]], [q[:, :0:-1], q]])
        x1 = np.concatenate((-self.grid.x1[:0:-1], self.grid.x1))
        x2 = np.concatenate((-self.grid.x2[:0:-1], self.grid.x2))
        return x1, x2, P


def default_grid(model: ContactModel, load: PiecewiseLinearLoad, t_max: float, nodes: int, margin: float = 1.3):
    """A grid whose rectangle holds the zero-order zone at t_max with a margin, ``nodes`` per x1 semi-axis."""
    z = zero_order.solve(ContactModel(model.e1, model.e2, model.mu, model.chi), load, [t_max])
    b, beta = float(z.b[0]), float(z.beta[0])
    if b <= 0:
        raise ValueError(f"load = {load!r} is zero at every time of t (up to t = {t_max:g}): there is no contact "
                         f"zone to size the grid by; give a load with F > 0 at some time, or an explicit grid")
    h = b / nodes
    return Grid(int(np.ceil(margin * nodes)), int(np.ceil(margin * nodes / beta)), h, h)


def memory_estimate(grid: Grid, steps: int) -> float:
    """Bytes that :func:`solve` needs on this grid for this many time steps, from measured LU fill.

    The stored history (pressure and contact set at every step) and the sparse LU factors of the contact
    block, whose fill was measured below 3 N log2(N) entries (nodes 48 to 400) of 12 bytes, taken twice, and a
    margin of a quarter: the peak resident memory was 0.87 to 0.97 of the sum without it (nodes 100 to 300,
    tests/test_memory.py).
    """
    N = float(grid.n1) * float(grid.n2)
    return 1.25 * (9.0 * N * steps + 72.0 * N * np.log2(max(N, 2.0)) + 600.0 * N)


def solve(model: ContactModel, load: PiecewiseLinearLoad, t, nodes: int = 40, grid: Grid | None = None,
          grow: bool = True, max_iter: int = 60) -> ReferenceSolution:
    """Solve the unilateral problem on the times ``t`` (starting at 0).

    ``nodes``: grid nodes per x1 semi-axis of the final zero-order zone (square cells); or an explicit
    ``grid``. If the contact zone reaches the edge of the rectangle, the rectangle is enlarged by half
    and the solve restarted (``grow=True``, at most three times) or :class:`DomainError` is raised.
    Requests whose memory (:func:`memory_estimate`) exceeds ``cartilage.inputs.MEMORY_LIMIT`` are refused.
    """
    t = problem.check(model, load, t, from_zero=True)
    nodes = inputs.integer("nodes", nodes, 4)
    max_iter = inputs.iterations("max_iter", max_iter)
    if not isinstance(grow, bool | np.bool_):
        raise TypeError(f"grow must be True or False, got {type(grow).__name__}")
    if grid is None:
        inputs.memory(memory_estimate(Grid(int(np.ceil(1.3 * nodes)), int(np.ceil(1.3 * nodes /
                      float(zero_order.beta0(model.e1)))), 1.0, 1.0), t.size),
                      f"the reference solution with nodes = {nodes} on {t.size} times")
        grid = default_grid(model, load, float(t[-1]), nodes)
    elif not isinstance(grid, Grid):
        raise TypeError(f"grid must be a cartilage.reference.Grid or None, got {type(grid).__name__}")
    elif not np.any(load(t) > 0):
        raise ValueError(f"load = {load!r} is zero at every time of t: there is no contact to resolve")
    for _ in range(4):
        inputs.memory(memory_estimate(grid, t.size), f"the reference solution on a {grid.n1} x {grid.n2} grid "
                                                     f"with {t.size} times")
        try:
            return _solve_on(model, load, t, grid, max_iter)
        except DomainError:
            if not grow:
                raise
            grid = Grid(int(np.ceil(1.5 * grid.n1)), int(np.ceil(1.5 * grid.n2)), grid.h1, grid.h2)
    raise DomainError("the contact zone still reaches the edge of a rectangle enlarged three times")


def _solve_on(model, load, t, grid, max_iter):
    lap, conv = _operators(grid, model.e2)
    X1, X2 = grid.mesh()
    psi1 = model.Psi1(X1, X2).ravel()
    model0 = ContactModel(model.e1, model.e2, model.mu, model.chi)
    s0 = (X1**2 + float(zero_order.beta0(model.e1)) ** 2 * X2**2).ravel()  # the zero-order zone is s0 < b0^2
    w = grid.weights()
    N = grid.n1 * grid.n2
    edge = np.zeros((grid.n1, grid.n2), bool)
    edge[-1, :] = edge[:, -1] = True
    edge = edge.ravel()
    F = load(t)
    n_t = t.size
    P_all = np.zeros((n_t, N))
    delta = np.zeros(n_t)
    iterations = np.zeros(n_t, int)
    memory = np.zeros(N)  # int_0^{t_{n-1}} Delta P dtau, trapezoidal
    lap_prev = np.zeros(N)
    S = np.zeros(N, bool)
    warned = False
    for n in range(n_t):
        h = t[n] - t[n - 1] if n else 0.0
        c = 1.0 + 0.5 * model.chi * h
        history = model.chi * (memory + 0.5 * h * lap_prev) if n else np.zeros(N)
        M = (-c * lap - model.eps * model.mu * conv).tocsr()
        q = model.mu * psi1 - history  # gap = q - mu delta + M P
        if F[n] <= 0:
            P, d, its = np.zeros(N), 0.0, 0
        else:
            # start from the last contact set joined with the zero-order zone now: at eps = 0 that is the answer
            # up to the nodes next to the boundary, so the iteration count does not grow with the grid
            S = S | (s0 < float(zero_order.solve(model0, load, [t[n]]).b[0]) ** 2)
            if not S.any():
                S[0] = True
            P, d, S, its = _active_set(M, q, w, F[n], model.mu, S, max_iter, t[n])
        if np.any(S & edge):
            raise DomainError(f"the contact zone reaches the edge of the rectangle at t = {t[n]:g} "
                              f"(extent {grid.extent[0]:.3g} x {grid.extent[1]:.3g})")
        if S.any() and not warned:
            S2 = S.reshape(grid.n1, grid.n2)
            across = min(int(S2[:, 0].sum()), int(S2[0, :].sum()))
            if across < MIN_NODES_ACROSS:
                warnings.warn(f"the contact zone spans only {across} grid nodes along a semi-axis at t = {t[n]:g}; "
                              f"refine the grid (nodes >= {MIN_NODES_ACROSS} across) for a meaningful solution",
                              CoarseGridWarning, stacklevel=3)
                warned = True
        lap_now = lap @ P
        if n:
            memory = memory + 0.5 * h * (lap_prev + lap_now)
        lap_prev = lap_now
        P_all[n], delta[n], iterations[n] = P, d, its
    P3 = P_all.reshape(n_t, grid.n1, grid.n2)
    return ReferenceSolution(model, load, t, grid, delta, P3, P3 > 0, P_all @ w, iterations)


def _active_set(M, q, w, F, mu, S, max_iter, when):
    """Primal-dual active set for P >= 0, gap = q - mu delta + M P >= 0, P gap = 0, w . P = F."""
    N = q.size
    changes = []
    for it in range(1, max_iter + 1):
        idx = np.flatnonzero(S)
        lu = splinalg.splu(M[idx][:, idx].tocsc())
        # bordered system: M_SS P_S - mu delta = -q_S, w_S . P_S = F, by two solves with one factorisation
        u = lu.solve(-q[idx])
        v = lu.solve(np.full(idx.size, mu))
        d = (F - w[idx] @ u) / (w[idx] @ v)
        P = np.zeros(N)
        P[idx] = u + d * v
        gap = q - mu * d + M @ P
        new = (P - gap) > 0
        changed = int(np.count_nonzero(new != S))
        changes.append(changed)
        if changed == 0:
            return P, d, S, it
        S = new
    raise ConvergenceError(f"the active-set iteration did not converge at t = {when:g} in {max_iter} iterations",
                           changes, what="active-set changes per iteration")
