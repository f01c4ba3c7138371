"""The inputs real users bring (issue 25's audit): small animals and gels are not unit mistakes, unit mistakes are
said, flat bones can be flat, a tabulated load ends where it ends, messages speak seconds, bad forces and shapes
are refused by name, shared cases cannot be changed, and the optional peers say what to install."""

import dataclasses
import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

from cartilage import ContactModel, StepLoad, TabulatedLoad, cases, first_order, physical, zero_order
from cartilage.physical import Joint, Layer


def _quietly(make):
    """``make()`` and every warning it gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = make()
    return out, caught


def _unit_warnings(caught):
    return [str(w.message) for w in caught if issubclass(w.category, physical.UnitWarning)]


MOUSE = Layer(thickness=35e-6, shear_modulus=0.3e6, permeability=1e-16, name="mouse tibia")


@pytest.mark.parametrize("make", [
    # a mouse knee: bone radii 0.5-0.9 mm, layers 30-40 um, a force of a fraction of a newton
    lambda: physical.solve(Joint(layers=(Layer(thickness=40e-6, shear_modulus=0.3e6, permeability=1e-16), MOUSE),
                                 radii=((0.7e-3, 0.9e-3), (0.5e-3, 0.8e-3))), StepLoad(0.5), [0.0, 1.0]),
    lambda: Layer(thickness=2e-3, shear_modulus=500.0, permeability=1e-13),  # a collagen gel
    lambda: Layer(thickness=2e-3, shear_modulus=5e3, permeability=1e-10),  # a fibrin gel
    lambda: Joint(layers=(MOUSE, MOUSE), radii=((1e3, 1e3), (0.7e-3, 0.9e-3))),  # a bone given as flat: R = 1 km
])
def test_small_animals_gels_and_flat_bones_are_not_unit_mistakes(make):
    _, caught = _quietly(make)
    assert _unit_warnings(caught) == []


@pytest.mark.parametrize("radii, hint", [
    (((30.0, 90.0), (200.0, -300.0)), "R1^(1) = 30 m is 1.25e+04 times the thickness 0.0024 m"),  # a human knee, mm
    (((0.7, 0.9), (0.5, 0.8)), "if it is in mm, give 0.0007 m"),  # a mouse knee in mm: 0.7 m is inside the range
])
def test_bone_radii_in_mm_are_said(radii, hint):
    layers = (Layer(thickness=2.4e-3, shear_modulus=0.45e6, permeability=1.6e-15), MOUSE) if radii[0][0] == 30.0 \
        else (MOUSE, MOUSE)
    _, caught = _quietly(lambda: Joint(layers=layers, radii=radii))
    assert any(hint in m for m in _unit_warnings(caught)), _unit_warnings(caught)


def test_a_load_tabulated_by_cumsum_reaches_its_last_time():
    """Steps of 0.1 s summed by cumsum end 3.6e-15 s away from 10 s; asking for 10 s is asking for the end."""
    t = np.concatenate(([0.0], np.cumsum(np.full(100, 0.1))))
    assert t[-1] != 10.0 and abs(t[-1] - 10.0) < 1e-12
    load = TabulatedLoad(t, 700.0 * np.minimum(t / 2.0, 1.0))
    res, _ = _quietly(lambda: physical.solve(presets_knee(), load, [0.0, 5.0, 10.0]))
    assert res.approach.shape == (3,) and np.all(np.diff(res.approach) > 0)


def test_a_time_beyond_a_tabulated_load_is_said_in_seconds():
    load = TabulatedLoad([0.0, 10.0], [0.0, 700.0])
    with pytest.raises(ValueError, match=r"t = 20 s is beyond the end of the tabulated load, 10 s"):
        _quietly(lambda: physical.solve(presets_knee(), load, [0.0, 20.0]))


def presets_knee():
    femur = Layer(thickness=2.4e-3, shear_modulus=0.45e6, permeability=1.6e-15)
    tibia = Layer(thickness=1.5e-3, shear_modulus=0.7e6, permeability=1.1e-15)
    return Joint(layers=(femur, tibia), radii=((0.035, 0.09), (0.2, -0.3)))


@pytest.mark.parametrize("force", [-500.0, -10.0, 0.0, math.nan, math.inf])
def test_bad_forces_are_refused_by_name(force):
    joint = presets_knee()
    for call in (lambda: joint.scales(force), lambda: joint.eps_hat(force, "consistent")):
        with pytest.raises(ValueError, match=r"force = .* must be > 0 and finite \(N\)"):
            call()


def test_validity_refuses_arrays_of_other_lengths():
    joint = presets_knee()
    with pytest.raises(ValueError, match="t has 2 times, semi_axes the shape \\(1, 2\\)"):
        physical.validity(joint, [0.0, 1.0], [[0.01, 0.02]], [0.01, 0.02])
    with pytest.raises(ValueError, match="strain \\(1,\\)"):
        physical.validity(joint, [0.0, 1.0], [[0.01, 0.02], [0.01, 0.02]], [0.01])


def test_the_shared_cases_cannot_be_changed_in_place():
    """cases.STEP.F_nodes[0] = 2.0 was accepted, and every later default case in the process was wrong."""
    before = zero_order.solve(cases.DEFAULT, cases.STEP, [0.0]).b[0]
    with pytest.raises(ValueError, match="read-only"):
        cases.STEP.F_nodes[0] = 2.0
    with pytest.raises(AttributeError, match="cannot be changed once made"):
        cases.STEP.tail_slope = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        cases.DEFAULT.mu = 3.0
    assert zero_order.solve(cases.DEFAULT, cases.STEP, [0.0]).b[0] == before
    assert abs(before - 1.296) < 5e-4  # b0(0) of the default case (the audit's value; 1.455 once F_nodes was 2)


def test_e1_a_rounding_above_one_is_the_sphere():
    """sqrt(B/A) for equal curvatures can come out 1 + 2e-16: it is e1 = 1, not a refusal; 1 + 1e-12 is refused."""
    assert ContactModel(1.0 + 2e-16, 0.8, 2.0, 1.0).e1 == 1.0
    with pytest.raises(ValueError, match="e1 = 1.000000000001 is outside its valid range"):
        ContactModel(1.0 + 1e-12, 0.8, 2.0, 1.0)


def test_a_far_point_has_a_finite_critical_time_or_a_clear_error():
    """Under a step load with chi = 1, K F = 1 + t: a point at s = 100^2 is reached at t = kappa s^3 - 1, finite;
    one so far that kappa s^3 overflows is refused, not reported as never reached."""
    sol = zero_order.solve(cases.DEFAULT, StepLoad(1.0), [0.0, 1.0])
    b0 = sol.b[0]  # K F(0) = 1: kappa b0^6 = 1
    t = sol.t_star(100.0, 0.0)
    assert abs(t - ((100.0 / b0) ** 6 - 1.0)) < 1e-12 * t
    with pytest.raises(ValueError, match="overflows double precision"):
        sol.t_star(1e60, 0.0)


def test_an_empty_point_set_gives_empty_pressures():
    t = np.linspace(0.0, 1.0, 11)
    fo = first_order.solve(cases.FIRST_ORDER, StepLoad(1.0), t)
    zo = zero_order.solve(cases.DEFAULT, StepLoad(1.0), t)
    for p in (fo.pressure([], []), zo.pressure([], []), fo.polynomial([], [])):
        assert p.shape[-1] == 0


def test_a_rigid_flat_at_55_percent_strain_is_said():
    """One layer against a rigid flat pressed to 55 % strain: a result, with the strain limit named."""
    layer = Layer(thickness=2e-3, shear_modulus=0.5e6, permeability=1e-15)
    joint = Joint(layers=(Layer.rigid(), layer), radii=((math.inf, math.inf), (0.03, 0.05)))
    res, caught = _quietly(lambda: physical.solve(joint, StepLoad(770.0), [0.0], order=1))
    assert 0.5 < res.strain[0] < 0.6
    assert "strain" in [f.name for f in res.validity]
    assert any(issubclass(w.category, physical.ValidityWarning) and "mean strain" in str(w.message) for w in caught)


@pytest.mark.parametrize("module", ["cartilage.studies.finite_strain.solver", "cartilage.studies.biphasic.solver",
                                    "cartilage.studies.biphasic.two_layer"])
def test_a_peer_without_ngsolve_says_what_to_install(module):
    """Imported where NGSolve is not installed (made so by hiding it), the module says in one line what to do."""
    code = ("import sys; sys.modules['ngsolve'] = None; sys.modules['netgen'] = None\n"
            "import importlib.util as u; u.find_spec = lambda name, *a: None if name in ('ngsolve', 'netgen') "
            "else __import__('importlib.util').util._find_spec(name, *a)\n"
            f"import {module}")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    last = result.stderr.strip().splitlines()[-1]
    assert result.returncode == 1
    assert last == (f"ModuleNotFoundError: {module} needs an optional peer; NGSolve is not installed: pip install -r "
                    f"requirements-fe.txt"), last


@pytest.mark.parametrize("make", [
    lambda: __import__("cartilage.studies.biphasic", fromlist=["thin_layer"]).thin_layer(0.05, [0.0, 1.0]),
    lambda: __import__("cartilage.studies.biphasic.creep", fromlist=["creep"]).thin_layer(
        (0.5, 2.0, 0.5), 0.05, [0.0, 1.0]),
], ids=["biphasic.thin_layer", "creep.thin_layer"])
def test_the_studies_thin_layer_limit_is_not_a_unit_mistake(make):
    """The biphasic peers' geometry is the thin-layer limit (R / h in the thousands, R of metres for h = 1 mm) on
    purpose: the creep chapter printed the UnitWarnings of that geometry until the studies said so."""
    out, caught = _quietly(make)
    assert _unit_warnings(caught) == []
    assert np.all(np.isfinite(out["delta"])) and out["delta"][1] > out["delta"][0] > 0  # creeps
