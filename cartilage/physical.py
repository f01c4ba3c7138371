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
from dataclasses import dataclass, field

import numpy as np

from . import first_order, inputs, reference, zero_order, zone
from .loads import PiecewiseLinearLoad, RampLoad, StepLoad
from .model import ContactModel

__all__ = ["Layer", "Joint", "Scales", "PhysicalSolution", "solve", "PRESETS", "TANGENTIAL_SIGN"]

#: the sign s of the tangential term in EqForPress for horizontal surface displacements (derived: +1; printed: -1)
TANGENTIAL_SIGN = +1.0


def _positive(name, value, unit, allow_inf=False):
    v = inputs.number(name, value, f"> 0 ({unit})") if not (allow_inf and value == math.inf) else math.inf
    inputs.require(v > 0, name, v, f"> 0 ({unit})")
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
        if self.permeability is None:
            raise ValueError("permeability is required (m^4/(N s); 0 for an impermeable, rigid layer)")
        k = inputs.number("permeability", self.permeability, ">= 0 (m^4/(N s))")
        inputs.require(k >= 0, "permeability", k, ">= 0 (m^4/(N s))")
        set_("permeability", k)
        given = {key: getattr(self, key) for key in ("aggregate_modulus", "poisson_ratio", "lame_lambda",
                                                      "youngs_modulus") if getattr(self, key) is not None}
        for key, value in given.items():
            if key == "poisson_ratio":
                nu = inputs.number(key, value, "in (-1, 0.5)")
                inputs.require(-1 < nu < 0.5, key, nu, "in (-1, 0.5) (an isotropic drained solid)")
                given[key] = nu
            elif key == "lame_lambda":
                given[key] = inputs.number(key, value, "finite (Pa)")
            else:
                given[key] = _positive(key, value, "Pa")
            set_(key, given[key])
        mu = _from_pair(given)
        if self.shear_modulus is not None:
            given_mu = _positive("shear_modulus", self.shear_modulus, "Pa", allow_inf=True)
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

    @classmethod
    def rigid(cls, name: str = "rigid flat") -> Layer:
        """A rigid, impermeable layer (the special case of Section 2: a rigid plane opposite one cartilage)."""
        return cls(thickness=1e-3, shear_modulus=math.inf, permeability=0.0, name=name)

    @property
    def compliance(self) -> float:
        """h^3 / (3 mu_s) (m^3/Pa): the instantaneous normal response to Delta P (``EqForW``)."""
        return self.thickness**3 / (3.0 * self.shear_modulus)

    @property
    def flow(self) -> float:
        """h k (m^5/(N s)): the creep response to int Delta P (``EqForW``, in physical time)."""
        return self.thickness * self.permeability

    @property
    def tangential(self) -> float:
        """h^2 / (2 mu_s) (m^3/N): u = -(h^2 / (2 mu_s)) grad P (``EqForU``)."""
        return self.thickness**2 / (2.0 * self.shear_modulus)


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
                R = inputs.number(name, R, "non-zero (m; inf for flat)") if R not in (math.inf, -math.inf) else R
                inputs.require(R != 0, name, R, "non-zero (m): convex > 0, concave < 0, math.inf flat")
                row.append(R)
            checked.append(tuple(row))
        object.__setattr__(self, "layers", tuple(self.layers))
        object.__setattr__(self, "radii", tuple(checked))
        A, B = (0.5 / checked[0][j] + 0.5 / checked[1][j] for j in (0, 1))
        for name, value in (("A", A), ("B", B)):
            inputs.require(value > 0, name, value,
                           "> 0 (1/m): the gap must open in that direction; a concave bone needs a larger "
                           "radius than the convex one facing it")
        object.__setattr__(self, "swapped", bool(B > A))

    def _axis(self, j):
        """The user's direction index (0 or 1) of the model's axis j."""
        return 1 - j if self.swapped else j

    def curvature(self, j, n=None):
        """1/(2 R_j) of bone n (or the sum over both bones): the gap's coefficient along model axis j."""
        bones = (0, 1) if n is None else (n,)
        return sum(0.5 / self.radii[b][self._axis(j)] for b in bones)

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
        return 1.0 / sum(layer.compliance for layer in self.layers)

    @property
    def chi(self) -> float:
        """Creep rate ``chi = m (h1 k1 + h2 k2)`` (1/s), derived; the compliance-weighted mean of 3 mu_n k_n/h_n^2."""
        return self.m * sum(layer.flow for layer in self.layers)

    @property
    def chi_printed(self) -> float:
        """The paper's ``chi = 3 mu1 k1/h1^2 + 3 mu2 k2/h2^2`` (1/s), kept for comparison (errata)."""
        return sum(3 * L.shear_modulus * L.permeability / L.thickness**2 for L in self.layers
                   if L.shear_modulus < math.inf)

    @property
    def tangential_coefficients(self):
        """(A~, B~) of ``TildePhi_Eq``: sum over layers of h_n^2 / (4 mu_n R_j^(n)) (m/Pa), model axes."""
        return tuple(sum(L.tangential * 0.5 / self.radii[n][self._axis(j)] for n, L in enumerate(self.layers))
                     for j in (0, 1))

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
        """``eps = -s A~/A`` (m^2/Pa): the weight of the tangential term in ``EqFP_new``'s form, derived sign."""
        return -TANGENTIAL_SIGN * self.tangential_coefficients[0] / self.A

    def scales(self, force: float) -> Scales:
        """Units of the dimensionless model for a reference force (N): L = (F/mu)^(1/6), F/L^2, 1/chi."""
        L = (force / self.mu) ** (1.0 / 6.0)
        return Scales(length=L, pressure=force / L**2, time=1.0 / self.chi if self.chi > 0 else 1.0, force=force)

    def eps_hat(self, force: float) -> float:
        """The dimensionless weight of the tangential term, ``eps mu^(2/3) F^(1/3)``."""
        return self.eps * self.mu ** (2.0 / 3.0) * force ** (1.0 / 3.0)

    def model(self, load: PiecewiseLinearLoad, tangential: bool = True):
        """The dimensionless ``ContactModel`` and the ``Scales`` that map it back, for a load in newtons.

        The reference force is the load's largest value in its table. With ``tangential=False`` the model
        has eps = 0 (and e2 = 1, which the zero-order solution does not use).
        """
        if not isinstance(load, PiecewiseLinearLoad):
            raise TypeError(f"load must be a cartilage load object in newtons and seconds (StepLoad, RampLoad, "
                            f"TabulatedLoad), got {type(load).__name__}")
        force = float(load.F_nodes.max()) if load.F_nodes.max() > 0 else float(load(load.t_nodes[-1] + 1.0))
        sc = self.scales(force)
        chi = 1.0 if self.chi > 0 else 0.0
        if not tangential:
            return ContactModel(self.e1, 1.0, 1.0, chi, 0.0), sc
        if self.e2 is None:
            At, Bt = self.tangential_coefficients
            raise ValueError(f"B~/A~ = {Bt:.3g}/{At:.3g} is not positive: the tangential term of this joint is not "
                             f"of the paper's form eps grad Psi_2 . grad P with Psi_2 = x1^2 + e2^2 x2^2; use order=0")
        return ContactModel(self.e1, self.e2, 1.0, chi, self.eps_hat(force)), sc


def _deformable_thickness(joint) -> float:
    """h1 + h2 over the layers that deform (finite shear modulus): the thickness the approach strains."""
    return sum(layer.thickness for layer in joint.layers if math.isfinite(layer.shear_modulus))


@dataclass(frozen=True)
class PhysicalSolution:
    """A solution in SI units; arrays indexed like ``t`` (s).

    ``semi_axes`` (m): along the model's x1 (the more curved direction) and x2; ``axes`` says which of the
    joint's directions these are. ``approach`` (m): delta_*; ``peak_pressure`` (Pa): P at the centre;
    ``area`` (m^2); ``strain``: delta_* / (h1 + h2), the thicknesses of the deformable layers (a rigid one,
    ``Layer.rigid()``, does not count). ``solution``: the dimensionless solution behind it.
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
    solution: object = field(repr=False)


def _grid(t, load, steps):
    """A time grid from 0 that holds the requested times and the load's breakpoints (model units)."""
    top = float(t[-1])
    if top == 0:
        return np.array([0.0]), np.array([0])
    breaks = load.breakpoints[load.breakpoints < top]
    grid = np.unique(np.concatenate((np.linspace(0.0, top, steps + 1), t, breaks)))
    return grid, np.searchsorted(grid, t)


def solve(joint: Joint, load: PiecewiseLinearLoad, t, order=0, steps: int = 400, nodes: int = 48) -> PhysicalSolution:
    """Contact sizes, approach and peak pressure of a joint under a load (N) at the times ``t`` (s).

    ``order=0``: the closed form without tangential displacements; ``order=1``: the first-order solution of
    the paper's model with the derived sign of the tangential term; ``order="reference"``: the numerical
    solution of that model (``cartilage.reference``, ``nodes`` per semi-axis). Orders 1 and "reference" are
    solved on ``steps`` time steps from 0 to max(t) (plus the requested times and the load's breakpoints).
    """
    if not isinstance(joint, Joint):
        raise TypeError(f"joint must be a physical.Joint, got {type(joint).__name__}")
    if order not in (0, 1, "reference"):
        raise ValueError(f"order = {order!r} is not one of 0, 1, 'reference'")
    steps = inputs.integer("steps", steps, 1, 10**6)
    model, sc = joint.model(load, tangential=order != 0)
    t = inputs.times(t)
    scaled = load.scaled(sc.time, sc.force)
    tau = t / sc.time
    if order == 0:
        sol = zero_order.solve(model, scaled, tau)
        axes = np.stack([sol.b, sol.b / sol.beta], axis=1)
        delta, peak, area = sol.delta, sol.pressure(0.0, 0.0), sol.area
    else:
        grid, keep = _grid(tau, scaled, steps)
        if order == 1:
            sol = first_order.solve(model, scaled, grid)
            u = zone.radius2(sol.beta, model.eps * sol.A, np.array([0.0, np.pi / 2]))
            axes = np.sqrt(sol.B[:, None] * u) / np.stack([np.ones_like(sol.beta), sol.beta], axis=1)
            delta, peak, area = sol.delta, sol.pressure(0.0, 0.0), sol.area
        else:
            sol = reference.solve(model, scaled, grid, nodes=nodes)
            axes, delta, peak, area = sol.semi_axes(), sol.delta, sol.peak, sol.area
        axes, delta, peak, area = axes[keep], delta[keep], peak[keep], area[keep]
    approach = joint.A * sc.length**2 * np.asarray(delta)
    names = ("second", "first") if joint.swapped else ("first", "second")
    note = f"semi_axes[:, 0] is along the joint's {names[0]} direction (the more curved), [:, 1] along its {names[1]}"
    return PhysicalSolution(t=t, order=order, semi_axes=np.asarray(axes) * sc.length, approach=approach,
                            peak_pressure=np.asarray(peak) * sc.pressure, area=np.asarray(area) * sc.length**2,
                            strain=approach / _deformable_thickness(joint), axes=note,
                            model=model, scales=sc, solution=sol)


# --------------------------------------------------------------------------- presets from the literature

def _knee(healthy: bool) -> Joint:
    # Athanasiou1991 (femur, creep indentation, human medial condyle), Keenan2009 (tibial plateau ranges),
    # Seidenstuecker2019 (tibial thickness 2.25 mm healthy, 2.00 mm medial OA; instantaneous modulus -39 %),
    # ShepherdSeedhom1999 (femoral thickness), KneeSurfacesFARO (radii: condyle 39 mm sagittal, 20 mm frontal;
    # plateau flat sagittally, -22 mm frontally)
    # OA (Seidenstuecker2019): tibial cartilage 2.00 mm against 2.25 mm (applied to both layers), modulus -39 %
    # (instantaneous; applied to the aggregate modulus); permeability x3 (an assumption inside the x2..x5 reported)
    h, H, k = (1.0, 1.0, 1.0) if healthy else (2.00 / 2.25, 0.61, 3.0)
    femur = Layer(thickness=h * 2.15e-3, aggregate_modulus=H * 0.59e6, poisson_ratio=0.13, permeability=k * 1.2e-15,
                  name="femoral condyle")
    tibia = Layer(thickness=h * 2.25e-3, aggregate_modulus=H * 0.80e6, poisson_ratio=0.02, permeability=k * 3.0e-15,
                  name="tibial plateau")
    return Joint((femur, tibia), ((0.039, 0.020), (math.inf, -0.022)),
                 name="knee, medial compartment" + ("" if healthy else ", osteoarthritic"))


def _hip() -> Joint:
    # Wyler2007 (thickness ranges), Jamali2013 (head radius), Bullough1968 (incongruity); moduli typical values
    layer = dict(aggregate_modulus=1.2e6, poisson_ratio=0.05, permeability=1.0e-15)
    return Joint((Layer(thickness=1.4e-3, name="femoral head", **layer), Layer(thickness=1.6e-3, name="acetabulum",
                                                                                **layer)),
                 ((0.024, 0.024), (-0.0245, -0.0245)), name="hip")


def _ankle() -> Joint:
    # Athanasiou1995 (ankle cartilage properties), TalarDome2019 (talar sagittal radius 19.4 mm); the tibial
    # radius and the nearly flat frontal profile (B > 0 is needed by the model) are assumptions
    layer = dict(aggregate_modulus=1.1e6, poisson_ratio=0.05, permeability=1.2e-15)
    talus, tibia = Layer(thickness=1.3e-3, name="talus", **layer), Layer(thickness=1.2e-3, name="distal tibia", **layer)
    return Joint((talus, tibia), ((0.0194, 0.5), (-0.021, math.inf)), name="ankle")


def _walking(peak: float, rise: float) -> RampLoad:
    return RampLoad(peak / rise, t_hold=rise)


#: name -> (Joint, load history in N and s, description, bibtex keys). Body weight 750 N where sources give BW.
PRESETS = {
    "knee, standing": (_knee(True), StepLoad(560.0),
                       "healthy medial knee, two-legged stance: 0.7 of 1.07 BW on the medial compartment, held",
                       ["Athanasiou1991", "Keenan2009", "ShepherdSeedhom1999", "Seidenstuecker2019", "Kutzner2010",
                        "KneeSurfacesFARO"]),
    "knee, walking": (_knee(True), _walking(1370.0, 0.15),
                      "healthy medial knee, walking: 0.7 of 2.61 BW reached in 0.15 s",
                      ["Athanasiou1991", "Keenan2009", "Kutzner2010", "KneeSurfacesFARO"]),
    "OA knee, standing": (_knee(False), StepLoad(560.0),
                          "osteoarthritic medial knee, stance: thickness x0.89, aggregate modulus x0.61, "
                          "permeability x3 of the healthy knee",
                          ["Seidenstuecker2019", "Ebrahimi2019", "Setton1999", "ArmstrongMow1982"]),
    "OA knee, walking": (_knee(False), _walking(1370.0, 0.15), "osteoarthritic medial knee, walking",
                         ["Seidenstuecker2019", "Ebrahimi2019", "Kutzner2010"]),
    "hip, standing": (_hip(), StepLoad(675.0), "hip, two-legged stance: 0.9 BW, held",
                      ["Wyler2007", "Jamali2013", "Bullough1968", "Bergmann2001"]),
    "hip, walking": (_hip(), _walking(1785.0, 0.15), "hip, walking: 2.38 BW reached in 0.15 s",
                     ["Bergmann2001", "Jamali2013"]),
    "ankle, standing": (_ankle(), StepLoad(375.0), "ankle, two-legged stance: 0.5 BW, held",
                        ["Athanasiou1995", "TalarDome2019"]),
    "ankle, walking": (_ankle(), _walking(2925.0, 0.4), "ankle, walking: 3.9 BW reached in 0.4 s (a model estimate)",
                       ["Athanasiou1995", "ProcterPaul1982", "TalarDome2019"]),
}


# --------------------------------------------------------------------------- the stored preset runs

#: the settings of the stored runs: time steps and reference grids (fine, and coarse for an error estimate)
PRESET_SETTINGS = {"steps": 200, "nodes": 48, "coarse_nodes": 32, "standing_times": [0.0, 600.0]}
PRESET_COMMAND = "python -m cartilage.physical book/data"
QUANTITIES = ("semi_axes", "approach", "peak_pressure", "area", "strain")


def preset_times(name: str, settings=PRESET_SETTINGS) -> list:
    """Reported times (s): loading and 10 minutes later for a held stance; the end of the rise for walking."""
    load = PRESETS[name][1]
    return list(settings["standing_times"]) if isinstance(load, StepLoad) else [float(load.t_hold)]


def groups(joint: Joint, load: PiecewiseLinearLoad) -> dict:
    """The joint's model parameters and scales, in SI units and dimensionless (for tables)."""
    model, sc = joint.model(load) if joint.e2 is not None else joint.model(load, tangential=False)
    return {"e1": joint.e1, "e2": joint.e2, "A": joint.A, "B": joint.B, "m": joint.m, "mu": joint.mu,
            "chi": joint.chi, "chi_printed": joint.chi_printed, "creep_time": 1.0 / joint.chi, "eps": joint.eps,
            "eps_hat": model.eps, "length": sc.length, "pressure": sc.pressure, "swapped": joint.swapped,
            "thickness": [layer.thickness for layer in joint.layers]}


def run_preset(name: str, settings=PRESET_SETTINGS, orders=("0", "1", "reference", "reference_coarse")) -> dict:
    """Orders 0, 1 and the reference (fine and coarse grid) for one preset at its reported times."""
    import warnings

    joint, load, description, keys = PRESETS[name]
    t = preset_times(name, settings)
    out = {"description": description, "references": keys, "t": t, "groups": groups(joint, load), "orders": {}}
    runs = {"0": dict(order=0), "1": dict(order=1, steps=settings["steps"]),
            "reference": dict(order="reference", steps=settings["steps"], nodes=settings["nodes"]),
            "reference_coarse": dict(order="reference", steps=settings["steps"], nodes=settings["coarse_nodes"])}
    for key, kwargs in runs.items():
        if key not in orders:
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                res = solve(joint, load, t, **kwargs)
            except (first_order.ValidityError, ValueError) as error:
                out["orders"][key] = {"error": str(error)}
                continue
        out["orders"][key] = {q: np.asarray(getattr(res, q)).tolist() for q in QUANTITIES}
        out["orders"][key]["warnings"] = sorted({str(w.message) for w in caught})
    return out


def run_presets(settings=PRESET_SETTINGS, progress=None) -> dict:
    data = {}
    for name in PRESETS:
        data[name] = run_preset(name, settings)
        if progress:
            progress(name)
    return data


def save_presets(data, folder) -> None:
    """Write ``presets.json``: the runs, with the settings and the command that made them."""
    import json
    from pathlib import Path

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    record = {"command": PRESET_COMMAND, "settings": PRESET_SETTINGS, "tangential_sign": TANGENTIAL_SIGN,
              "note": "SI units; semi_axes along the model's x1 (the more curved direction) and x2; see "
                      "cartilage/physical.py", "presets": data}
    (folder / "presets.json").write_text(json.dumps(record, indent=1) + "\n")


def load_presets(folder=None) -> dict:
    """Read ``presets.json`` (default: the book's ``book/data``)."""
    import json
    from pathlib import Path

    folder = Path(__file__).resolve().parent.parent / "book" / "data" if folder is None else Path(folder)
    return json.loads((folder / "presets.json").read_text())


def main(argv=None) -> int:
    import sys
    from pathlib import Path

    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0]) if argv else Path(__file__).resolve().parent.parent / "book" / "data"
    data = run_presets(progress=lambda name: print("done", name, flush=True))
    save_presets(data, folder)
    print("wrote", folder / "presets.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
