"""The zero-order scales of the biphasic peer's two-layer contact runs (no NGSolve needed): the force and radius that
give a chosen contact radius and strain, the layers' stiffness m and the creep rates."""

from __future__ import annotations

import math

__all__ = ["zero_order"]


def zero_order(layer2, h_over_a, strain):
    """F, R, a0, m, chi and the printed sum for layer 1 = (1, 1, 1) and ``layer2 = (h, mu_s, k)``: R and F are
    chosen so that the zero-order contact radius at t = 0+ is a0 = 1 / h_over_a (over h1) and the approach
    ``strain (h1 + h2)``: m = 1 / (h1^3/(3 mu1) + h2^3/(3 mu2)), a0^6 = 96 R F / (pi m) (``b0^6 = 48 K F /
    (pi A m)`` with A = 1/(2R)), approach a0^2 / (4R)."""
    h2, mu2, k2 = layer2
    m = 1.0 / (1.0 / 3.0 + h2**3 / (3.0 * mu2))
    a0 = 1.0 / h_over_a
    R = a0**2 / (4.0 * strain * (1.0 + h2))
    F = math.pi * m * a0**6 / (96.0 * R)
    return {"F": F, "R": R, "a0": a0, "m": m, "chi": m * (1.0 + h2 * k2), "chi_printed": 3.0 + 3.0 * mu2 * k2 / h2**2,
            "delta0": a0**2 / (4.0 * R)}
