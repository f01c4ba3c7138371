"""The dimensionless contact model of the governing equation ``EqFP_new``.

The paper reduces the unilateral contact of two thin biphasic cartilage layers
on elliptic-paraboloid bones to

    Delta P + chi * int_0^t Delta P dtau
        = mu * (Psi_1(x) - delta(t) - eps * grad Psi_2 . grad P)        (EqFP_new)

with Psi_j(x) = x1^2 + e_j^2 x2^2 (``Psi_Eq``), boundary conditions ``Bound1``,
``Bound2`` and the equilibrium condition ``load``. Five numbers define it; this
module holds them and nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import inputs

__all__ = ["ContactModel", "LIMITS", "parameter"]

#: an e1 up to this is 1 (the axisymmetric case): sqrt(B/A) for B = A computed in floating point, two units in the
#: last place
E1_ROUND_OFF = 1.0 + 4.0 * np.finfo(float).eps

#: the valid ranges (closed unless marked open): outside them double-precision arithmetic, not the model,
#: would decide the answer (e1 -> 0 makes the zone a slit; mu and chi span 24 decades here)
LIMITS = {
    "e1": (1e-6, 1.0, "in [1e-06, 1] (A >= B, Psi_Eq)"),
    "e2": (1e-6, 1e6, "in [1e-06, 1e+06]"),
    "mu": (1e-12, 1e12, "in [1e-12, 1e+12]"),
    "chi": (0.0, 1e12, "in [0, 1e+12] (0: the elastic limit)"),
    "eps": (-1e6, 1e6, "in [-1e+06, 1e+06]"),
}


def parameter(name: str, value) -> float:
    """One parameter of the model, validated against :data:`LIMITS` (also used for chi by loads and volterra)."""
    low, high, valid = LIMITS[name]
    return inputs.in_range(name, value, low, high, valid)


@dataclass(frozen=True)
class ContactModel:
    """Dimensionless parameters of ``EqFP_new`` (definitions under ``Psi_Eq``).

    Parameters
    ----------
    e1 : float
        ``sqrt(B/A)``, the shape of the initial gap Psi_1. The paper takes
        ``A >= B`` without loss of generality, so ``0 < e1 <= 1``; ``e1 = 1``
        is the axisymmetric case. Valid: ``[1e-6, 1]``.
    e2 : float
        ``sqrt(B~/A~)``, the shape of Psi_2 in the tangential term; ``e2 > 0`` (valid: ``[1e-6, 1e6]``).
    mu : float
        ``A m``, the ratio of the gap curvature to the layers' compliance; ``mu > 0``
        (valid: ``[1e-12, 1e12]``).
    chi : float
        Relaxation rate of the Volterra operator ``Operator`` in the time unit of
        the paper's scaling; ``chi >= 0`` (``chi = 0`` is the elastic,
        incompressible limit; valid: ``[0, 1e12]``).
    eps : float
        ``A~/A``, the weight of the tangential displacements. Any value in
        ``[-1e6, 1e6]`` is accepted; ``eps = 0`` is the problem of Argatov and Mishuris solved in
        closed form (Section 4.1), a negative value flips the sign of the
        tangential term. The asymptotics assume ``|eps| mu << chi``
        (``parameters``), which this class does not enforce.

    Numbers may be Python or numpy scalars (or 0-d arrays); they are stored as
    floats. The ranges are :data:`LIMITS`: a bad value raises ``ValueError``
    naming the parameter and its range, a non-number ``TypeError``.
    """

    e1: float
    e2: float
    mu: float
    chi: float
    eps: float = 0.0

    def __post_init__(self) -> None:
        for name in LIMITS:
            value = getattr(self, name)
            if name == "e1" and isinstance(value, float | np.floating) and 1.0 < value <= E1_ROUND_OFF:
                value = 1.0  # sqrt(B/A) of a sphere can come out a unit in the last place above 1
            object.__setattr__(self, name, parameter(name, value))

    def Psi1(self, x1, x2):
        """Initial gap ``Psi_1 = x1^2 + e1^2 x2^2`` (``Psi_Eq``)."""
        return x1 * x1 + self.e1**2 * x2 * x2

    def Psi2(self, x1, x2):
        """Tangential weight ``Psi_2 = x1^2 + e2^2 x2^2`` (``Psi_Eq``)."""
        return x1 * x1 + self.e2**2 * x2 * x2
