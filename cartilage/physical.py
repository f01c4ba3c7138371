"""Physical quantities: two cartilage layers on two bones, in SI units, mapped onto the dimensionless model.

This is the one place where physical parameters meet :class:`cartilage.ContactModel` (Section 2).

The thin-layer relations (``EqForW``, ``EqForU``, derived in ``symbolic.thin_layer_displacements``) give,
for a biphasic layer of thickness h, solid shear modulus mu_s and permeability k, bonded to a rigid
impermeable bone and loaded by a frictionless, impermeable contact,

    w = (h^3 / (3 mu_s)) Delta P + h k int_0^t Delta P dtau,      u = -(h^2 / (2 mu_s)) grad P

in metres, pascals and seconds. Two layers pressed by the same P add their normal displacements, so

    Delta P + chi int_0^t Delta P dtau = m (Phi - delta_* + s grad Phi~ . grad P)          (EqForPress)

with ``1/m = h1^3/(3 mu1) + h2^3/(3 mu2)`` (``m``, as printed), ``chi = m (h1 k1 + h2 k2)`` (the printed
``chi = sum 3 mu_n k_n / h_n^2`` is twice this for identical layers: errata), ``Phi = A x1^2 + B x2^2`` with
``A = 1/(2 R1^(1)) + 1/(2 R1^(2))``, ``B`` likewise (``Phi_Eq``), and the tangential weight
``Phi~ = A~ x1^2 + B~ x2^2`` with ``A~ = sum h_n^2 / (4 mu_n R1^(n))``. The sign s is +1 for horizontal
surface displacements (the material point above x came from x - u: ``symbolic.gap_kinematics``); the paper
prints Phi(x + u), i.e. s = -1 (errata). In the paper's form ``EqFP_new`` this is

    mu = A m [Pa/m^4],  e1 = sqrt(B/A),  e2 = sqrt(B~/A~),  eps = -s A~/A [m^2/Pa],  delta = delta_* / A [m^2].

None of these is dimensionless except e1 and e2. Scaling lengths with ``L = (F_ref/mu)^(1/6)`` (about the
contact size), pressures with ``F_ref / L^2`` and time with ``1/chi`` leaves ``ContactModel(e1, e2, mu=1,
chi=1, eps_hat)`` with ``eps_hat = eps mu^(2/3) F_ref^(1/3)``: the solution depends on e1, e2, eps_hat and
the shape of the load history only. eps_hat is of the order of the layers' strain (about 1.2 delta/h for one
layer on a flat).

Assumptions (Ateshian et al. 1994; Argatov and Mishuris 2011): each layer thin (h much smaller than the
contact size), linear biphasic with intrinsically incompressible constituents, bonded to a rigid impermeable
bone; the contact is frictionless and impermeable (for two permeable layers the sum w1 + w2 still obeys the
relation); small strains; times short against the lateral drainage time a^2 / (H_A k), a the contact size.
"""

from __future__ import annotations

import math
import numbers
import re
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import first_order, inputs, reference, relations, zero_order
from .loads import END_TOLERANCE, PiecewiseLinearLoad
from .model import ContactModel

__all__ = ["Layer", "Joint", "Scales", "PhysicalSolution", "solve", "TANGENTIAL_SIGN", "KINEMATICS",
           "DEFAULT_KINEMATICS", "UnitWarning",
           "ValidityWarning", "Limit", "LIMITS", "Finding", "validity", "PLAUSIBLE", "FLAT_RADIUS",
           "RADIUS_OVER_THICKNESS"]

#: the sign s of the tangential term in EqForPress for horizontal surface displacements (derived: +1; printed: -1)
TANGENTIAL_SIGN = +1.0

#: the readings of the tangential displacements in the gap, each a kinematic term ``s grad Phi~ . grad P`` of
#: EqForPress (the tangential chapter compares them with a finite-strain finite-element peer):
#:
#: * ``"none"``: no term (eps = 0): the thin-layer model without tangential displacements;
#: * ``"consistent"``: every term of first order in the strain that the exact gap gives,
#:   ``-sum u_n . grad w_n`` (``symbolic.formulation.consistent_gap``): Phi~ = ell_bar Phi, s = -1, so
#:   eps = ell_bar and e2 = e1 (ell_bar: ``relations.consistent_weight``; exact for one layer, or two with equal
#:   creep rates 3 mu_n k_n / h_n^2, and at t = 0; otherwise the layers' instantaneous shares);
#: * ``"as printed"``: the paper's ``EqForPhi``, ``Phi^(n)(x + u_n)``: s = -1 with A~, B~ of ``TildePhi_Eq``;
#: * ``"horizontal"``: ``Phi^(n)(x - u_n)``, horizontal surface displacements: s = +1 (:data:`TANGENTIAL_SIGN`).
#:
#: None of them is the complete first order of the contact geometry: the contact traction is inclined to the layer
#: and shears it, which cancels the ``grad Phi . grad P`` form for one layer on a rigid body and leaves a term of
#: another form (``symbolic.formulation.shear_thinning``), outside the paper's model.
KINEMATICS = ("none", "consistent", "as printed", "horizontal")
#: the reading the finite-strain peer supports at the elastic instant (tangential chapter): at equal force the
#: exact contact geometry and the finite-strain law of the layer together move the approach by a small fraction of
#: the strain, where the contact geometry alone moves it by three quarters of the strain and the kinematic readings
#: predict half of it, of either sign, or nothing
DEFAULT_KINEMATICS = "none"


class UnitWarning(UserWarning):
    """A physical input far outside the range of articular cartilage and joints: most likely a unit mistake."""


class ValidityWarning(UserWarning):
    """A physical solution outside the range in which the model holds (the message says which limit, and why)."""


#: the ranges of the joints and tissues users study, in SI units: (low, high, unit, typical value, other units a
#: value may have been given in, with their factors to SI). A value outside is most likely in another unit, which
#: :class:`UnitWarning` says. Each range is the span of the values below, widened tenfold on both sides:
#:
#: * thickness: 30-40 um (mouse knees) to 6 mm (human patella);
#: * modulus: 500 Pa (a collagen gel's shear modulus), agarose and PEG gels (kPa) and cartilage's 0.01-20 MPa;
#: * permeability: 1e-17 to 1e-13 m^4/(N s) for cartilage (often given in mm^4/(N s)), 1e-10 for a fibrin gel;
#: * radius: 0.5-0.9 mm (mouse femoral condyles and tibial plateaus) to about 0.1 m (the flattest human surfaces);
#:   a radius of :data:`FLAT_RADIUS` or more is a flat bone (as ``math.inf`` is), not a unit mistake;
#: * force: joint forces up to 8 body weights.
#:
#: The small animals and gels are the cases of the issue-25 audit (``tests/test_physical.py`` runs them); cartilage
#: and the joints are the presets' sources (``cartilage/studies/presets.py``).
PLAUSIBLE = {
    "thickness": (3e-6, 1e-1, "m", 2e-3, (("mm", 1e-3), ("um", 1e-6))),
    "modulus": (1e1, 1e9, "Pa", 5e5, (("MPa", 1e6), ("kPa", 1e3))),
    "permeability": (1e-18, 1e-9, "m^4/(N s)", 1e-15, (("mm^4/(N s)", 1e-12), ("units of 1e-15 m^4/(N s)", 1e-15))),
    "radius": (5e-5, 1.0, "m", 3e-2, (("mm", 1e-3),)),
    "force": (1e-4, 1e5, "N", 7e2, (("kN", 1e3),)),
}
#: a bone's radius over its layer's thickness, at most: the flattest surfaces of human joints (R about 0.1 m) over
#: their thinnest layers (about 0.5 mm) give 200, mouse knees 15-30; tenfold that. A radius beyond it (and below
#: :data:`FLAT_RADIUS`) is most likely in mm where the thickness is in m (:class:`UnitWarning`)
RADIUS_OVER_THICKNESS = 2000.0
#: a bone radius (m) from which on a bone counts as flat: ten thousand times the largest joint's; its gap 1/(2R) is
#: below 1e-6 of a knee's. Such a radius is taken as given (the gap it implies), with no unit warning
FLAT_RADIUS = 1e3


def _plausible(name, value, kind):
    """Warn (UnitWarning) when a value lies outside :data:`PLAUSIBLE`: its name, value, unit and the likely unit."""
    low, high, unit, typical, others = PLAUSIBLE[kind]
    size = abs(value)
    if size == 0 or size == math.inf or low <= size <= high or (kind == "radius" and size >= FLAT_RADIUS):
        return
    # the other unit that brings the value nearest to a typical one, among those that bring it into the range
    fits = [(abs(math.log(size * factor / typical)), other, value * factor) for other, factor in others
            if low <= size * factor <= high]
    guess = f"; if it is in {min(fits)[1]}, give {min(fits)[2]:.3g} {unit}" if fits else ""
    warnings.warn(f"{name} = {value:g} {unit} is far outside the range of articular cartilage and joints "
                  f"({low:g} to {high:g} {unit} in magnitude): the library takes {unit}{guess}", UnitWarning,
                  stacklevel=4)


def _real(name, value, valid):
    """A real number, inf allowed: numbers and numpy scalars; TypeError naming ``name`` for anything else."""
    v = inputs._scalar(value)
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    v = float(v)
    inputs.require(not math.isnan(v), name, v, valid)
    return v


def _positive(name, value, unit, allow_inf=False):
    v = _real(name, value, f"> 0 ({unit})")
    inputs.require(v > 0 and (allow_inf or v < math.inf), name, v, f"> 0 and finite ({unit})" if not allow_inf
                   else f"> 0 ({unit}; inf for a rigid layer)")
    return v


@dataclass(frozen=True)
class Layer:
    """A cartilage layer: thickness (m), solid shear modulus (Pa), permeability (m^4/(N s)).

    The thin-layer relations need only the shear modulus mu_s of the solid matrix; sources often give
    instead the aggregate modulus H_A = lambda_s + 2 mu_s with the drained Poisson ratio nu_s, or Young's
    modulus E_s with nu_s, or the first Lame coefficient lambda_s. Give ``shear_modulus`` or exactly one of
    the pairs (aggregate_modulus, poisson_ratio), (aggregate_modulus, lame_lambda), (youngs_modulus,
    poisson_ratio), (lame_lambda, poisson_ratio); the conversions are

        mu_s = H_A (1 - 2 nu) / (2 (1 - nu)) = (H_A - lambda_s) / 2 = E_s / (2 (1 + nu)) = lambda_s (1 - 2 nu) / (2 nu).

    Valid ranges: h > 0, mu_s > 0 (inf: a rigid layer, which must then be impermeable, k = 0), k >= 0,
    -1 < nu < 1/2. ``aggregate_modulus`` is kept when it is given or follows from the inputs (it sets the
    lateral drainage time of the validity range); it does not enter the model.
    """

    thickness: float
    shear_modulus: float | None = None
    permeability: float | None = None
    aggregate_modulus: float | None = None
    poisson_ratio: float | None = None
    lame_lambda: float | None = None
    youngs_modulus: float | None = None
    name: str = ""

    def __post_init__(self) -> None:
        set_ = lambda key, value: object.__setattr__(self, key, value)  # noqa: E731
        set_("thickness", _positive("thickness", self.thickness, "m"))
        _plausible("thickness", self.thickness, "thickness")
        if self.permeability is None:
            raise ValueError("permeability is required (m^4/(N s); 0 for an impermeable, rigid layer)")
        k = inputs.in_range("permeability", self.permeability, 0.0, valid=">= 0 (m^4/(N s))")
        _plausible("permeability", k, "permeability")
        set_("permeability", k)
        given = {key: getattr(self, key) for key in ("aggregate_modulus", "poisson_ratio", "lame_lambda",
                                                      "youngs_modulus") if getattr(self, key) is not None}
        for key, value in given.items():
            if key == "poisson_ratio":
                nu = inputs.in_range(key, value, -1.0, 0.5, "in (-1, 0.5) (an isotropic drained solid)",
                                     open_low=True, open_high=True)
                given[key] = nu
            elif key == "lame_lambda":
                given[key] = inputs.number(key, value, "finite (Pa)")  # near 0 for nu near 0: no range
            else:
                given[key] = _positive(key, value, "Pa")
                _plausible(key, given[key], "modulus")
            set_(key, given[key])
        mu = _from_pair(given)
        if self.shear_modulus is not None:
            given_mu = _positive("shear_modulus", self.shear_modulus, "Pa", allow_inf=True)
            _plausible("shear_modulus", given_mu, "modulus")
            if mu is not None and not math.isclose(mu, given_mu, rel_tol=1e-6):
                raise ValueError(f"shear_modulus = {given_mu!r} Pa disagrees with the other moduli given, which "
                                 f"imply {mu!r} Pa; give one description of the solid")
            mu = given_mu
        if mu is None:
            raise ValueError("give shear_modulus, or one of the pairs (aggregate_modulus, poisson_ratio), "
                             "(aggregate_modulus, lame_lambda), (youngs_modulus, poisson_ratio), "
                             "(lame_lambda, poisson_ratio)")
        inputs.require(mu > 0, "shear_modulus", mu, "> 0 (Pa): check the moduli given")
        if mu == math.inf and k > 0:
            raise ValueError(f"permeability = {k!r} must be 0 for a rigid layer (shear_modulus = inf): a rigid "
                             f"solid cannot expel fluid")
        set_("shear_modulus", mu)
        if self.aggregate_modulus is None and mu < math.inf:
            nu, lam = given.get("poisson_ratio"), given.get("lame_lambda")
            if nu is not None:
                set_("aggregate_modulus", 2 * mu * (1 - nu) / (1 - 2 * nu))
            elif lam is not None:
                set_("aggregate_modulus", lam + 2 * mu)

    @property
    def rigid_layer(self) -> bool:
        """Whether the layer does not deform (shear_modulus = inf)."""
        return self.shear_modulus == math.inf

    @property
    def drainage_modulus(self) -> float:
        """The aggregate modulus H_A (Pa) where known, else 2 mu_s (drained Poisson ratio 0, the smallest H_A)."""
        return self.aggregate_modulus if self.aggregate_modulus is not None else 2.0 * self.shear_modulus

    @classmethod
    def rigid(cls, name: str = "rigid flat") -> Layer:
        """A rigid, impermeable layer (the special case of Section 2: a rigid plane opposite one cartilage)."""
        return cls(thickness=1e-3, shear_modulus=math.inf, permeability=0.0, name=name)

    @property
    def compliance(self) -> float:
        """h^3 / (3 mu_s) (m^3/Pa): the instantaneous normal response to Delta P (``EqForW``)."""
        return relations.compliance(self.thickness, self.shear_modulus)

    @property
    def flow(self) -> float:
        """h k (m^5/(N s)): the creep response to int Delta P (``EqForW``, in physical time)."""
        return relations.flow(self.thickness, self.permeability)

    @property
    def tangential(self) -> float:
        """h^2 / (2 mu_s) (m^3/N): u = -(h^2 / (2 mu_s)) grad P (``EqForU``)."""
        return relations.tangential(self.thickness, self.shear_modulus)


def _from_pair(given):
    H, nu, lam, E = (given.get(k) for k in ("aggregate_modulus", "poisson_ratio", "lame_lambda", "youngs_modulus"))
    pairs = [(H is not None and nu is not None, lambda: H * (1 - 2 * nu) / (2 * (1 - nu))),
             (H is not None and lam is not None, lambda: (H - lam) / 2),
             (E is not None and nu is not None, lambda: E / (2 * (1 + nu))),
             (lam is not None and nu is not None and nu != 0, lambda: lam * (1 - 2 * nu) / (2 * nu))]
    values = [f() for ok, f in pairs if ok]
    if len(given) > 2 or (len(given) == 2 and not values):
        raise ValueError(f"the moduli {sorted(given)} do not form one of the accepted pairs; give shear_modulus, or "
                         f"(aggregate_modulus, poisson_ratio), (aggregate_modulus, lame_lambda), "
                         f"(youngs_modulus, poisson_ratio), (lame_lambda, poisson_ratio)")
    if len(given) == 1 and "poisson_ratio" not in given:
        raise ValueError(f"{next(iter(given))} alone does not fix the shear modulus; add poisson_ratio or "
                         f"give shear_modulus")
    return values[0] if values else None


@dataclass(frozen=True)
class Scales:
    """The units of the dimensionless model: length L (m), pressure (Pa), time (s), force (N)."""

    length: float
    pressure: float
    time: float
    force: float


@dataclass(frozen=True)
class Joint:
    """Two layers on two bones. ``radii = ((R1, R2) of bone 1, (R1, R2) of bone 2)`` in metres.

    R1 is the radius of curvature along the first direction, R2 along the second; convex positive, concave
    negative, ``math.inf`` flat (``surfaces``). Layer n is bonded to bone n. The gap Phi = A x1^2 + B x2^2
    (``Phi_Eq``) must open in both directions, A > 0 and B > 0. The model takes x1 along the larger curvature
    (A >= B, ``Psi_Eq``); if the second direction is the more curved one, the axes are exchanged and
    ``swapped`` is True.
    """

    layers: tuple
    radii: tuple
    name: str = ""
    swapped: bool = field(init=False)

    def __post_init__(self) -> None:
        if not (isinstance(self.layers, tuple | list) and len(self.layers) == 2
                and all(isinstance(x, Layer) for x in self.layers)):
            raise TypeError("layers must be two physical.Layer objects, (layer on bone 1, layer on bone 2)")
        try:
            radii = tuple(tuple(r) for r in self.radii)
        except TypeError:
            raise TypeError("radii must be ((R1, R2) of bone 1, (R1, R2) of bone 2), in metres") from None
        if len(radii) != 2 or any(len(r) != 2 for r in radii):
            raise TypeError("radii must be ((R1, R2) of bone 1, (R1, R2) of bone 2), in metres")
        checked = []
        for n, pair in enumerate(radii, start=1):
            row = []
            for j, R in enumerate(pair, start=1):
                name = f"R{j}^({n})"
                R = _real(name, R, "non-zero (m): convex > 0, concave < 0, math.inf flat")
                inputs.require(R != 0, name, R, "non-zero (m): convex > 0, concave < 0, math.inf flat")
                _plausible(name, R, "radius")
                row.append(R)
            checked.append(tuple(row))
        if all(layer.rigid_layer for layer in self.layers):
            raise ValueError("both layers are rigid (shear_modulus = inf): at least one layer must deform for the "
                             "bones to approach each other")
        for n, (layer, pair) in enumerate(zip(self.layers, checked, strict=True), start=1):
            for j, R in enumerate(pair, start=1):
                ratio = abs(R) / layer.thickness
                if not layer.rigid_layer and RADIUS_OVER_THICKNESS < ratio and abs(R) < FLAT_RADIUS:
                    warnings.warn(f"R{j}^({n}) = {R:g} m is {ratio:.3g} times the thickness {layer.thickness:g} m of "
                                  f"the layer on bone {n}, more than the {RADIUS_OVER_THICKNESS:g} of any joint: if "
                                  f"it is in mm, give {R * 1e-3:.3g} m (a flat bone: R >= {FLAT_RADIUS:g} m or "
                                  f"math.inf)", UnitWarning, stacklevel=3)
        object.__setattr__(self, "layers", tuple(self.layers))
        object.__setattr__(self, "radii", tuple(checked))
        A, B = (relations.gap_coefficient(checked[0][j], checked[1][j]) for j in (0, 1))
        for name, value in (("A", A), ("B", B)):
            inputs.require(value > 0, name, value,
                           "> 0 (1/m): the gap must open in that direction; a concave bone needs a larger "
                           "radius than the convex one facing it")
        object.__setattr__(self, "swapped", bool(B > A))

    def _axis(self, j):
        """The user's direction index (0 or 1) of the model's axis j."""
        return 1 - j if self.swapped else j

    def curvature(self, j, n=None):
        """1/(2 R_j) of bone n (or the sum over both bones, ``Phi_Eq``): the gap's coefficient along model axis j."""
        if n is None:
            return relations.gap_coefficient(self.radii[0][self._axis(j)], self.radii[1][self._axis(j)])
        return 1 / (2 * self.radii[n][self._axis(j)])

    @property
    def A(self) -> float:
        """Gap coefficient along the model's x1, the more curved direction (1/m, ``Phi_Eq``)."""
        return self.curvature(0)

    @property
    def B(self) -> float:
        """Gap coefficient along the model's x2 (1/m, ``Phi_Eq``)."""
        return self.curvature(1)

    @property
    def m(self) -> float:
        """The layers' combined stiffness ``m`` = 1 / (h1^3/(3 mu1) + h2^3/(3 mu2)) (Pa/m^3)."""
        return relations.stiffness(*(layer.compliance for layer in self.layers))

    @property
    def chi(self) -> float:
        """Creep rate ``chi = m (h1 k1 + h2 k2)`` (1/s), derived; the compliance-weighted mean of 3 mu_n k_n/h_n^2."""
        return relations.creep_rate(self.m, *(layer.flow for layer in self.layers))

    @property
    def chi_printed(self) -> float:
        """The paper's ``chi = 3 mu1 k1/h1^2 + 3 mu2 k2/h2^2`` (1/s), kept for comparison (errata)."""
        return sum(3 * L.shear_modulus * L.permeability / L.thickness**2 for L in self.layers
                   if L.shear_modulus < math.inf)

    @property
    def tangential_coefficients(self):
        """(A~, B~) of ``TildePhi_Eq``: sum over layers of h_n^2 / (4 mu_n R_j^(n)) (m/Pa), model axes."""
        t1, t2 = (layer.tangential for layer in self.layers)
        return tuple(relations.tangential_coefficient(t1, self.radii[0][self._axis(j)], t2,
                                                      self.radii[1][self._axis(j)]) for j in (0, 1))

    @property
    def e1(self) -> float:
        return math.sqrt(self.B / self.A)

    @property
    def e2(self) -> float | None:
        """sqrt(B~/A~), or None where B~/A~ <= 0 (the tangential term is then not of the paper's form Psi_2)."""
        At, Bt = self.tangential_coefficients
        return math.sqrt(Bt / At) if At != 0 and Bt / At > 0 else None

    @property
    def mu(self) -> float:
        """``mu = A m`` (Pa/m^4)."""
        return self.A * self.m

    @property
    def eps(self) -> float:
        """``eps = -s A~/A`` (m^2/Pa) with s = +1: the weight of the tangential term in the horizontal reading only
        (``tangential_term("horizontal")[0]``); :meth:`tangential_term` gives it for any reading."""
        return -TANGENTIAL_SIGN * self.tangential_coefficients[0] / self.A

    @property
    def tau(self) -> float:
        """tau (m^2/Pa): the consistent kinematics' weight, ``relations.consistent_weight`` of the two layers."""
        (l1, l2) = self.layers
        return relations.consistent_weight(l1.tangential, l1.compliance, l2.tangential, l2.compliance)

    def tangential_term(self, kinematics: str = DEFAULT_KINEMATICS) -> tuple:
        """(eps in m^2/Pa, e2) of ``EqFP_new`` for a reading of the tangential displacements (:data:`KINEMATICS`);
        e2 is None where the reading's Phi~ is not of the paper's form (B~/A~ <= 0)."""
        if kinematics not in KINEMATICS:
            raise ValueError(f"kinematics = {kinematics!r} is not one of {', '.join(map(repr, KINEMATICS))}")
        if kinematics == "none":
            return 0.0, 1.0
        if kinematics == "consistent":
            return self.tau, self.e1
        sign = TANGENTIAL_SIGN if kinematics == "horizontal" else -1.0
        return -sign * self.tangential_coefficients[0] / self.A, self.e2

    def scales(self, force: float) -> Scales:
        """Units of the dimensionless model for a reference force (N, > 0 and finite): L = (F/mu)^(1/6), F/L^2,
        1/chi."""
        force = _force(force)
        L = (force / self.mu) ** (1.0 / 6.0)
        return Scales(length=L, pressure=force / L**2, time=1.0 / self.chi if self.chi > 0 else 1.0, force=force)

    def eps_hat(self, force: float, kinematics: str) -> float:
        """The dimensionless weight of the tangential term, ``eps mu^(2/3) F^(1/3)``, in a reading that the caller
        names (:data:`KINEMATICS`; 0 in "none", :data:`DEFAULT_KINEMATICS`). ``force`` in N, > 0 and finite."""
        return self.tangential_term(kinematics)[0] * self.mu ** (2.0 / 3.0) * _force(force) ** (1.0 / 3.0)

    def model(self, load: PiecewiseLinearLoad, tangential: bool = True, kinematics: str = DEFAULT_KINEMATICS):
        """The dimensionless ``ContactModel`` and the ``Scales`` that map it back, for a load in newtons.

        The reference force is the load's largest value in its table (or, for a ramp without end, its value one
        second after its table). ``kinematics`` is the reading of the tangential term (:data:`KINEMATICS`;
        default :data:`DEFAULT_KINEMATICS`). With ``tangential=False`` or ``kinematics="none"`` the model has
        eps = 0 (and e2 = 1, which the zero-order solution does not use).
        """
        if not isinstance(load, PiecewiseLinearLoad):
            raise TypeError(f"load must be a cartilage load object in newtons and seconds (StepLoad, RampLoad, "
                            f"TabulatedLoad), got {type(load).__name__}")
        force = reference_force(load)
        sc = self.scales(force)
        chi = 1.0 if self.chi > 0 else 0.0
        if not tangential:
            return ContactModel(self.e1, 1.0, 1.0, chi, 0.0), sc
        eps, e2 = self.tangential_term(kinematics)
        if e2 is None:
            At, Bt = self.tangential_coefficients
            raise ValueError(f"B~/A~ = {Bt:.3g}/{At:.3g} is not positive: the tangential term of this joint is not "
                             f"of the paper's form eps grad Psi_2 . grad P with Psi_2 = x1^2 + e2^2 x2^2 in the "
                             f"{kinematics!r} reading; use kinematics='consistent' or 'none', or order=0")
        return ContactModel(self.e1, e2, 1.0, chi, self.eps_hat(force, kinematics)), sc


def _force(force) -> float:
    """A force in newtons: a real number > 0 and finite."""
    return inputs.in_range("force", force, 0.0, valid="> 0 and finite (N)", open_low=True)


def reference_force(load: PiecewiseLinearLoad) -> float:
    """The force (N) that sets the model's units: the load's largest tabulated value; ValueError if it is 0 for ever."""
    top = float(load.F_nodes.max())
    if top > 0:
        return top
    if load.tail_slope:  # a ramp from zero: its value one second after its table
        return float(load(load.t_nodes[-1] + 1.0))
    raise ValueError(f"load = {load!r} is zero at every time (F = 0 N): there is no contact to compute; give a "
                     f"load with F > 0 at some time")


def _deformable_thickness(joint) -> float:
    """h1 + h2 over the layers that deform (finite shear modulus): the thickness the approach strains."""
    return sum(layer.thickness for layer in joint.layers if not layer.rigid_layer)


# --------------------------------------------------------------------------- where the model holds

@dataclass(frozen=True)
class Limit:
    """A bound of the model's validity: ``what`` must stay at or below ``limit``, for the reason ``why``."""

    name: str
    limit: float
    what: str
    why: str

    def message(self, value: float, t: float) -> str:
        return (f"{self.what} is {value:.2g} at t = {t:g} s, beyond the model's limit {self.limit:g}: {self.why}")


#: the bounds every physical solution is checked against (:func:`validity`); each limit with its source
LIMITS = (
    Limit("strain", 0.10, "the mean strain of the layers, approach / (h1 + h2),",
          "the model is linear (small strain); the terms it drops are of relative size of the strain itself "
          "(formulation chapter), 10 % at this limit"),
    Limit("zone_over_radius", 0.45, "a semi-axis of the contact zone over a bone's radius of curvature",
          "the paraboloid x^2/(2R) of surfaces departs from the bone's circle by x^2/(4R^2), 5 % at this limit, and "
          "the zone may leave the articular surface"),
    Limit("thickness_over_zone", 0.10, "a layer's thickness over the smaller semi-axis, h/b,",
          "the thin-layer model errs by about 15 % in force at a given approach at h/b = 0.1 and by 54 % at 0.2 "
          "(thin-layer chapter)"),
    Limit("time_over_drainage", 1.0, "the time over a layer's lateral drainage time b^2 / (H_A k)",
          "by then the fluid has drained sideways out of the zone, which the thin-layer model neglects: its creep "
          "never stops, while a real layer reaches its drained equilibrium"),
)


@dataclass(frozen=True)
class Finding:
    """A limit of :data:`LIMITS` that a solution exceeds: the largest ratio ``value``, at time ``t`` (s)."""

    name: str
    value: float
    limit: float
    t: float
    message: str


def ratios(joint: Joint, t, semi_axes, strain) -> dict:
    """The quantities that :data:`LIMITS` bound, at every time: arrays keyed by the limits' names.

    ``semi_axes`` (m) along the model's x1 and x2, one row per time, ``strain`` approach / (h1 + h2), one per time.
    H_A is a layer's :attr:`Layer.drainage_modulus` (2 mu_s when only the shear modulus is known).
    """
    t = inputs.times(t)
    semi_axes = inputs.non_negative("semi_axes", semi_axes)
    strain = inputs.real_array("strain", strain)
    if semi_axes.shape != (t.size, 2) or strain.shape != t.shape:
        raise ValueError(f"semi_axes must have one row (b1, b2) per time and strain one value per time: t has "
                         f"{t.size} times, semi_axes the shape {semi_axes.shape}, strain {strain.shape}")
    zone_radius = np.zeros(len(t))
    for n in (0, 1):
        for j in (0, 1):
            R = joint.radii[n][joint._axis(j)]
            if math.isfinite(R):
                zone_radius = np.maximum(zone_radius, semi_axes[:, j] / abs(R))
    b = semi_axes[:, 0]
    deformable = [layer for layer in joint.layers if not layer.rigid_layer]
    with np.errstate(divide="ignore", invalid="ignore"):
        thin = np.where(b > 0, max(layer.thickness for layer in deformable) / np.where(b > 0, b, 1.0), 0.0)
        rates = [layer.drainage_modulus * layer.permeability for layer in deformable if layer.permeability > 0]
        drainage = (np.where(b > 0, np.asarray(t, dtype=float) * max(rates) / np.where(b > 0, b, 1.0) ** 2, 0.0)
                    if rates else np.zeros(len(t)))
    return {"strain": np.asarray(strain, dtype=float), "zone_over_radius": zone_radius,
            "thickness_over_zone": thin, "time_over_drainage": drainage}


def validity(joint: Joint, t, semi_axes, strain) -> tuple:
    """The limits of :data:`LIMITS` that the solution exceeds at some time, as :class:`Finding` s (worst time)."""
    found = []
    for limit, (name, values) in zip(LIMITS, ratios(joint, t, semi_axes, strain).items(), strict=True):
        k = int(np.argmax(values))
        if values[k] > limit.limit:
            found.append(Finding(name, float(values[k]), limit.limit, float(t[k]),
                                 limit.message(float(values[k]), float(t[k]))))
    return tuple(found)


@dataclass(frozen=True)
class PhysicalSolution:
    """A solution in SI units; arrays indexed like ``t`` (s).

    ``semi_axes`` (m): along the model's x1 (the more curved direction) and x2; ``axes`` says which of the
    joint's directions these are. ``approach`` (m): delta_*; ``peak_pressure`` (Pa): P at the centre;
    ``area`` (m^2); ``strain``: delta_* / (h1 + h2), the thicknesses of the deformable layers (a rigid one,
    ``Layer.rigid()``, does not count). ``validity``: the limits of the model (:data:`LIMITS`) that this
    solution exceeds, as :class:`Finding` s; :func:`solve` also warns about each (:class:`ValidityWarning`).
    ``solution``: the dimensionless solution behind it; ``kinematics``: the reading of the tangential term.
    """

    t: np.ndarray
    order: object
    semi_axes: np.ndarray
    approach: np.ndarray
    peak_pressure: np.ndarray
    area: np.ndarray
    strain: np.ndarray
    axes: str
    model: ContactModel
    scales: Scales
    validity: tuple = ()
    solution: object = field(repr=False, default=None)
    kinematics: str = DEFAULT_KINEMATICS


def _grid(t, load, steps):
    """A time grid from 0 that holds the requested times and the load's breakpoints (model units)."""
    top = float(t[-1])
    if top == 0:
        return np.array([0.0]), np.array([0])
    breaks = load.breakpoints[load.breakpoints < top]
    grid = np.unique(np.concatenate((np.linspace(0.0, top, steps + 1), t, breaks)))
    return grid, np.searchsorted(grid, t)


def _order(order):
    """0, 1 or "reference", exactly: a bool or a float is not an order."""
    if isinstance(order, str):
        if order == "reference":
            return order
    elif isinstance(order, numbers.Integral) and not isinstance(order, bool) and order in (0, 1):
        return int(order)
    raise ValueError(f"order = {order!r} is not one of 0, 1, 'reference'")


def solve(joint: Joint, load: PiecewiseLinearLoad, t, order=0, steps: int = 400, nodes: int = 48,
          kinematics: str = DEFAULT_KINEMATICS) -> PhysicalSolution:
    """Contact sizes, approach and peak pressure of a joint under a load (N) at the times ``t`` (s).

    ``order=0``: the closed form without tangential displacements; ``order=1``: the first-order solution of
    the paper's model with the tangential term of the reading ``kinematics`` (:data:`KINEMATICS`; by default
    :data:`DEFAULT_KINEMATICS`, "none", under which order 1 reproduces order 0); ``order="reference"``: the
    numerical solution of that model (``cartilage.reference``, ``nodes`` per semi-axis). Orders 1 and "reference" are
    solved on ``steps`` time steps from 0 to max(t) (plus the requested times and the load's breakpoints).

    The solution lists, and warns about (:class:`ValidityWarning`), every limit of the model it exceeds
    (:data:`LIMITS`: strain, zone against the bones' radii, thickness against the zone, time against the lateral
    drainage time); a force far from any joint's warns as a likely unit mistake (:class:`UnitWarning`).
    """
    if not isinstance(joint, Joint):
        raise TypeError(f"joint must be a physical.Joint, got {type(joint).__name__}")
    order = _order(order)
    steps = inputs.integer("steps", steps, 1, 10**6)
    if kinematics not in KINEMATICS:
        raise ValueError(f"kinematics = {kinematics!r} is not one of {', '.join(map(repr, KINEMATICS))}")
    model, sc = joint.model(load, tangential=order != 0, kinematics=kinematics)
    _plausible("the load's largest force F", sc.force, "force")
    t = inputs.times(t)
    if t[-1] > load.t_end * (1.0 + END_TOLERANCE):
        raise ValueError(f"t = {t[-1]:g} s is beyond the end of the tabulated load, {load.t_end:g} s: ask for times "
                         f"up to {load.t_end:g} s, or tabulate the load further")
    if joint.chi * t[-1] > inputs.MAX_CHI_T:
        raise ValueError(
            f"t = {t[-1]:g} s is beyond the model's reach for this joint: chi t = {joint.chi * t[-1]:.3g} exceeds "
            f"{inputs.MAX_CHI_T:g} (chi = {joint.chi:.3g} 1/s, a creep time of {1 / joint.chi:.3g} s); cartilage "
            f"creeps over minutes to hours; check the permeabilities (m^4/(N s), about 1e-15 for cartilage)")
    scaled = load.scaled(sc.time, sc.force)
    tau = t / sc.time
    if order == 0:
        sol, keep = zero_order.solve(model, scaled, tau), slice(None)
    else:
        grid, keep = _grid(tau, scaled, steps)
        sol = (_first_order(joint, model, sc, scaled, grid) if order == 1
               else _reference(model, sc, scaled, grid, nodes))
    # every solution offers the same quantities (cartilage.solution), on its own grid
    axes, delta, peak, area = sol.semi_axes()[keep], sol.delta[keep], sol.peak[keep], sol.area[keep]
    approach = joint.A * sc.length**2 * np.asarray(delta)
    names = ("second", "first") if joint.swapped else ("first", "second")
    note = f"semi_axes[:, 0] is along the joint's {names[0]} direction (the more curved), [:, 1] along its {names[1]}"
    semi_axes, strain = np.asarray(axes) * sc.length, approach / _deformable_thickness(joint)
    found = validity(joint, t, semi_axes, strain)
    for finding in found:
        warnings.warn(finding.message, ValidityWarning, stacklevel=2)
    return PhysicalSolution(t=t, order=order, semi_axes=semi_axes, approach=approach,
                            peak_pressure=np.asarray(peak) * sc.pressure, area=np.asarray(area) * sc.length**2,
                            strain=strain, axes=note, model=model, scales=sc, validity=found, solution=sol,
                            kinematics=kinematics)


def _in_seconds(text: str, sc: Scales) -> str:
    """A solver's message with its times ("t = 0.5", in units of the creep time 1/chi) said in seconds."""
    return re.sub(r"t = ([-+.\deE]+)", lambda m: f"t = {float(m.group(1)) * sc.time:.3g} s", text)


def _reference(model, sc, load, grid, nodes):
    """reference.solve, with the times of its warnings and failures in seconds."""
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", reference.CoarseGridWarning)
            sol = reference.solve(model, load, grid, nodes=nodes)
    except (reference.DomainError, reference.ConvergenceError) as error:
        error.args = (_in_seconds(str(error), sc),)
        raise
    for w in caught:
        if issubclass(w.category, reference.CoarseGridWarning):
            warnings.warn(_in_seconds(str(w.message), sc), w.category, stacklevel=3)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return sol


def _first_order(joint, model, sc, load, grid):
    """first_order.solve, with its failures said in the joint's terms: eps is set by the joint, not by the caller."""
    def seconds(text):  # the dimensionless time is t / (creep time 1/chi): say it in seconds
        return _in_seconds(text, sc)

    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", first_order.AccuracyWarning)
            sol = first_order.solve(model, load, grid)
        for w in caught:
            if issubclass(w.category, first_order.AccuracyWarning):
                warnings.warn(seconds(str(w.message)), first_order.AccuracyWarning, stacklevel=3)
            else:
                warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
        return sol
    except (first_order.ValidityError, first_order.ConvergenceError) as error:
        reason = seconds(getattr(error, "reason", str(error)))
        raise type(error)(f"order=1 fails for this joint under this load: {reason}. The weight of the tangential "
                          f"term is the joint's own (eps_hat = {model.eps:.3g} at F = {sc.force:g} N), so the "
                          f"first-order expansion does not apply; use order=0 or order='reference'",
                          *(() if isinstance(error, first_order.ValidityError) else (error.history,))) from error
