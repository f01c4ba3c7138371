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

import math
from dataclasses import dataclass

__all__ = ["ContactModel"]


def _require(condition: bool, name: str, value: float, valid: str) -> None:
    if not condition:
        raise ValueError(f"{name} = {value!r} is outside its valid range: {name} must be {valid}")


@dataclass(frozen=True)
class ContactModel:
    """Dimensionless parameters of ``EqFP_new`` (definitions under ``Psi_Eq``).

    Parameters
    ----------
    e1 : float
        ``sqrt(B/A)``, the shape of the initial gap Psi_1. The paper takes
        ``A >= B`` without loss of generality, so ``0 < e1 <= 1``; ``e1 = 1``
        is the axisymmetric case.
    e2 : float
        ``sqrt(B~/A~)``, the shape of Psi_2 in the tangential term; ``e2 > 0``.
    mu : float
        ``A m``, the ratio of the gap curvature to the layers' compliance; ``mu > 0``.
    chi : float
        Relaxation rate of the Volterra operator ``Operator`` in the time unit of
        the paper's scaling; ``chi >= 0`` (``chi = 0`` is the elastic,
        incompressible limit).
    eps : float
        ``A~/A``, the weight of the tangential displacements. Any finite value is
        accepted; ``eps = 0`` is the problem of Argatov and Mishuris solved in
        closed form (Section 4.1), a negative value flips the sign of the
        tangential term. The asymptotics assume ``|eps| mu << chi``
        (``parameters``), which this class does not enforce.
    """

    e1: float
    e2: float
    mu: float
    chi: float
    eps: float = 0.0

    def __post_init__(self) -> None:
        for name in ("e1", "e2", "mu", "chi", "eps"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
            if not math.isfinite(value):
                raise ValueError(f"{name} = {value!r} is outside its valid range: {name} must be finite")
            object.__setattr__(self, name, float(value))
        _require(0.0 < self.e1 <= 1.0, "e1", self.e1, "in (0, 1] (A >= B, Psi_Eq)")
        _require(self.e2 > 0.0, "e2", self.e2, "> 0")
        _require(self.mu > 0.0, "mu", self.mu, "> 0")
        _require(self.chi >= 0.0, "chi", self.chi, ">= 0")

    def Psi1(self, x1, x2):
        """Initial gap ``Psi_1 = x1^2 + e1^2 x2^2`` (``Psi_Eq``)."""
        return x1 * x1 + self.e1**2 * x2 * x2

    def Psi2(self, x1, x2):
        """Tangential weight ``Psi_2 = x1^2 + e2^2 x2^2`` (``Psi_Eq``)."""
        return x1 * x1 + self.e2**2 * x2 * x2
