"""Non-decreasing load histories F(t) and their Volterra images K F(t).

The paper assumes a non-decreasing load so that the contact zone only grows
(``monotone``); the integral identities of Section 3 and the zero-order solution
rely on it. Every load here is piecewise linear in t, which covers the step,
the ramp-and-hold and any tabulated history, and makes

    K F(t) = F(t) + chi * int_0^t F(tau) dtau                            (Operator)

piecewise quadratic: it and its inverse are evaluated in closed form.

A step load is applied at ``t = 0``: ``F(0) = F0``, so ``K F(0) = F0`` and the
contact zone has a finite size from the start.
"""

from __future__ import annotations

import numpy as np

from . import inputs
from .model import parameter

__all__ = ["PiecewiseLinearLoad", "StepLoad", "RampLoad", "TabulatedLoad", "MAX_LOAD", "MIN_LOAD", "END_TOLERANCE"]

#: forces, rates and tail slopes are at most this, so that K F stays finite for every valid chi and t
MAX_LOAD = 1e100
#: and positive ones at least this: far below it K F is subnormal and loses its significant digits
MIN_LOAD = 1e-100
#: a time this far (relative) beyond a tabulated load's last node is that node: the round-off of a sum of the
#: steps (``np.cumsum``; 1e6 steps leave about 1e-10), not a request beyond the table
END_TOLERANCE = 1e-9


class PiecewiseLinearLoad:
    """A non-negative, non-decreasing, piecewise-linear load F(t), t >= 0.

    Parameters
    ----------
    t, F : array_like
        Nodes ``0 = t[0] < t[1] < ...`` and the values of F there; F is linear
        between nodes.
    tail_slope : float
        Slope of F after the last node. ``None`` means F is defined only up to
        ``t[-1]`` and evaluating it later raises ``ValueError``.
    """

    def __init__(self, t, F, tail_slope: float | None = 0.0):
        t = np.atleast_1d(inputs.real_array("t", t))
        F = np.atleast_1d(inputs.real_array("F", F))
        if t.ndim != 1 or t.shape != F.shape:
            raise ValueError(f"t and F must be 1-D arrays of equal length, got shapes {t.shape} and {F.shape}")
        if t.size == 0:
            raise ValueError("t and F must hold at least one node (t = 0 and F(0)), got empty arrays")
        inputs.require(F.max() <= MAX_LOAD, "F", float(F.max()), f"0 or in [{MIN_LOAD:g}, {MAX_LOAD:g}]")
        tiny = (F > 0) & (F < MIN_LOAD)
        if np.any(tiny):
            inputs.require(False, "F", float(F[tiny][0]), f"0 or in [{MIN_LOAD:g}, {MAX_LOAD:g}]")
        if t[0] != 0.0:
            raise ValueError(f"the load history must start at t = 0, got t[0] = {float(t[0])!r}")
        steps = np.diff(t)
        if np.any(steps <= 0):
            i = int(np.argmax(steps <= 0)) + 1
            raise ValueError(
                f"load times must be strictly increasing: t[{i}] = {float(t[i])!r} <= t[{i - 1}] = {float(t[i - 1])!r}"
            )
        if np.any(F < 0):
            i = int(np.argmax(F < 0))
            raise ValueError(f"a load must be non-negative (F >= 0): F(t={float(t[i])!r}) = {float(F[i])!r}")
        if np.any(np.diff(F) < 0):
            i = int(np.argmax(np.diff(F) < 0)) + 1
            raise ValueError(
                f"the load must be non-decreasing (monotone): F decreases at t = {float(t[i])!r} "
                f"(F = {float(F[i - 1])!r} before, {float(F[i])!r} there); the model assumes a growing contact zone"
            )
        if tail_slope is not None:
            tail_slope = inputs.in_range("tail_slope", tail_slope, 0.0, MAX_LOAD,
                                         f"in [0, {MAX_LOAD:g}] (a non-decreasing load)")
        # the nodes cannot be changed in place: a load is shared (cartilage.cases) and its integrals are cached below
        t.setflags(write=False)
        F.setflags(write=False)
        self.t_nodes = t
        self.F_nodes = F
        self.tail_slope = tail_slope
        self.t_end = np.inf if tail_slope is not None else float(t[-1])
        self._slopes = np.append(np.diff(F) / steps, 0.0 if tail_slope is None else tail_slope)
        # int_0^{t_i} F, exact for the piecewise-linear F
        self._int_nodes = np.concatenate(([0.0], np.cumsum(0.5 * steps * (F[:-1] + F[1:]))))
        self._slopes.setflags(write=False)
        self._int_nodes.setflags(write=False)
        self._frozen = True

    def __setattr__(self, name, value):
        if getattr(self, "_frozen", False):
            raise AttributeError(f"a load cannot be changed once made ({type(self).__name__}.{name}): make a new one")
        super().__setattr__(name, value)

    @property
    def onset(self) -> float:
        """The last time at which F (and so K F) is still zero before it grows: 0 unless F starts at zero.

        The zone appears there, and grows like a fractional power of the time since (b0^2 ~ (t - onset)^(1/3)).
        """
        if self.F_nodes[0] > 0:
            return 0.0
        positive = np.flatnonzero((self.F_nodes > 0) | (self._slopes > 0))
        return float(self.t_nodes[positive[0]]) if positive.size else float(self.t_nodes[-1])

    @property
    def breakpoints(self) -> np.ndarray:
        """Times after 0 where dF/dt jumps; K F is smooth between them."""
        return self.t_nodes[1:]

    def _segment(self, t):
        t = inputs.real_array("t", t, "finite and >= 0 (load times)")
        if t.size and t.min() < 0:
            inputs.require(False, "t", float(t.min()), "finite and >= 0 (load times)")
        if np.any(t > self.t_end):
            if np.max(t) > self.t_end * (1.0 + END_TOLERANCE):
                raise ValueError(
                    f"t = {float(np.max(t))!r} is beyond the end of the tabulated load (t <= {self.t_end!r})"
                )
            t = np.minimum(t, self.t_end)  # within round-off of the last node
        i = np.clip(np.searchsorted(self.t_nodes, t, side="right") - 1, 0, self.t_nodes.size - 1)
        return t, i, t - self.t_nodes[i]

    def __call__(self, t):
        """F(t)."""
        t, i, u = self._segment(t)
        return self.F_nodes[i] + self._slopes[i] * u

    def integral(self, t):
        """int_0^t F(tau) dtau, exact."""
        t, i, u = self._segment(t)
        return self._int_nodes[i] + self.F_nodes[i] * u + 0.5 * self._slopes[i] * u * u

    def K(self, t, chi: float):
        """K F(t) = F(t) + chi int_0^t F (``Operator``), exact."""
        chi = parameter("chi", chi)
        return self(t) + chi * self.integral(t)

    def dK(self, t, chi: float):
        """d/dt K F(t) = F'(t) + chi F(t), right derivative at the nodes."""
        chi = parameter("chi", chi)
        t, i, u = self._segment(t)
        return self._slopes[i] + chi * (self.F_nodes[i] + self._slopes[i] * u)

    def K_inverse(self, y, chi: float):
        """The earliest t with K F(t) >= y, exact; ``inf`` if K F never reaches y.

        This is the critical time t_* of ``F_t_ast``: the moment when the
        growing zero-order contact zone reaches a point.
        """
        chi = parameter("chi", chi)
        y = inputs.real_array("y", y)
        KF_nodes = self.F_nodes + chi * self._int_nodes
        i = np.clip(np.searchsorted(KF_nodes, y, side="left") - 1, 0, None)
        dy = np.maximum(y - KF_nodes[i], 0.0)
        Fi, si = self.F_nodes[i], self._slopes[i]
        a = 0.5 * chi * si
        b = si + chi * Fi
        root = np.sqrt(b * b + 4.0 * a * dy)
        denom = b + root
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(dy > 0, 2.0 * dy / denom, 0.0)
        t = self.t_nodes[i] + u
        if np.isfinite(self.t_end):
            # a y that exceeds K F(t_end) by rounding only (a cube of a cube root, say) maps to t_end
            within = y <= KF_nodes[-1] * (1.0 + 1e-12)
            t = np.where(within, np.minimum(t, self.t_end), np.inf)
        reachable = (np.isfinite(t) & (denom > 0)) | (dy == 0)
        return np.where(reachable, t, np.inf)

    def scaled(self, time_unit: float, force_unit: float) -> PiecewiseLinearLoad:
        """The same history in other units: time in multiples of ``time_unit``, force of ``force_unit``.

        ``F'(t') = F(t' time_unit) / force_unit``; piecewise linear again, so K and its inverse stay exact.
        """
        time_unit = inputs.in_range("time_unit", time_unit, 0.0, valid="> 0", open_low=True)
        force_unit = inputs.in_range("force_unit", force_unit, 0.0, valid="> 0", open_low=True)
        tail = None if self.tail_slope is None else self.tail_slope * time_unit / force_unit
        return PiecewiseLinearLoad(self.t_nodes / time_unit, self.F_nodes / force_unit, tail_slope=tail)

    def __repr__(self) -> str:
        name = type(self).__name__
        return f"{name}(t={self.t_nodes.tolist()}, F={self.F_nodes.tolist()}, tail_slope={self.tail_slope})"


class StepLoad(PiecewiseLinearLoad):
    """F(t) = F0 for t >= 0: the creep test."""

    def __init__(self, F0: float):
        valid = f"in [{MIN_LOAD:g}, {MAX_LOAD:g}] (a step load)"
        F0 = inputs.in_range("F0", F0, MIN_LOAD, MAX_LOAD, valid)
        self.F0 = F0
        super().__init__([0.0], [self.F0], tail_slope=0.0)

    def __repr__(self) -> str:
        return f"StepLoad(F0={self.F0!r})"


class RampLoad(PiecewiseLinearLoad):
    """F(t) = rate * t up to ``t_hold``, then held at ``rate * t_hold``.

    With ``t_hold=None`` the ramp goes on for ever. F(0) = 0: the contact zone
    starts as a point.
    """

    def __init__(self, rate: float, t_hold: float | None = None):
        valid = f"in [{MIN_LOAD:g}, {MAX_LOAD:g}] (a ramp load)"
        rate = inputs.in_range("rate", rate, MIN_LOAD, MAX_LOAD, valid)
        if t_hold is not None:
            t_hold = inputs.number("t_hold", t_hold, "> 0 or None")
            inputs.require(t_hold > 0 and rate * t_hold <= MAX_LOAD, "t_hold", t_hold,
                           f"> 0 or None, with rate * t_hold <= {MAX_LOAD:g}")
        self.rate = rate
        self.t_hold = t_hold
        if t_hold is None:
            super().__init__([0.0], [0.0], tail_slope=self.rate)
        else:
            super().__init__([0.0, self.t_hold], [0.0, self.rate * self.t_hold], tail_slope=0.0)

    def __repr__(self) -> str:
        return f"RampLoad(rate={self.rate!r}, t_hold={self.t_hold!r})"


class TabulatedLoad(PiecewiseLinearLoad):
    """F given at times ``0 = t[0] < t[1] < ...``, linear in between, defined up to ``t[-1]``."""

    def __init__(self, t, F):
        super().__init__(t, F, tail_slope=None)

    def __repr__(self) -> str:
        return f"TabulatedLoad(t={self.t_nodes.tolist()}, F={self.F_nodes.tolist()})"
