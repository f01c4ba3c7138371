"""Moments of the gap functions over an elliptic contact zone (``IntPhi_kl``).

    A_{k,l}(omega) = iint_omega Psi_1^k Psi_2^l dx,   Psi_j = x1^2 + e_j^2 x2^2,

over the ellipse ``x1^2/b^2 + beta^2 x2^2/b^2 <= 1`` (``domain``): semi-axis b
along x1 and b/beta along x2. The closed form is ``A_{kl}_int_fin``; it follows
from the polar substitution ``x1 = b r cos(theta)``, ``x2 = (b/beta) r sin(theta)``
and the Beta integral ``Gamma``, which holds for all p, q >= 0.
"""

from __future__ import annotations

from math import comb, factorial, pi

import numpy as np

__all__ = ["A"]


def _check_order(name: str, value) -> int:
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise ValueError(f"{name} = {value!r} is outside its valid range: {name} must be an integer >= 0")
    return int(value)


def A(k, l, b, beta, e1, e2):
    """A_{k,l} over the ellipse with semi-axes b and b/beta, closed form (``A_{kl}_int_fin``).

    Exact for integers ``k, l >= 0``; vectorised (numpy broadcasting) over
    ``b``, ``beta``, ``e1`` and ``e2``. Requires ``b >= 0`` and ``beta > 0``.
    """
    k = _check_order("k", k)
    l = _check_order("l", l)
    b = np.asarray(b, dtype=float)
    beta = np.asarray(beta, dtype=float)
    if np.any(b < 0):
        raise ValueError("b is outside its valid range: the semi-axis b must be >= 0")
    if np.any(beta <= 0):
        raise ValueError("beta is outside its valid range: the axis ratio beta must be > 0")
    n = k + l
    r1 = np.asarray(e1, dtype=float) ** 2 / beta**2
    r2 = np.asarray(e2, dtype=float) ** 2 / beta**2
    total = 0.0
    for i in range(k + 1):
        for j in range(l + 1):
            m = i + j
            weight = factorial(2 * m) * factorial(2 * (n - m)) / (factorial(m) * factorial(n - m))
            total = total + comb(k, i) * comb(l, j) * weight * r1**i * r2**j
    return 2 * pi * b**2 * (b / 2) ** (2 * n) / (beta * (2 * n + 2) * factorial(n)) * total
