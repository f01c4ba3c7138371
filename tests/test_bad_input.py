"""Every public entry point against bad input: one table, one row per case.

Each row is a call, the exception it must raise and a word its message must contain (the parameter's
name, or what is wrong). The last table holds inputs that are valid and must be accepted: numpy scalars,
0-d arrays, integers where floats are meant.
"""

import math

import numpy as np
import pytest

from cartilage import (
    ContactModel,
    RampLoad,
    StepLoad,
    TabulatedLoad,
    cases,
    first_order,
    physical,
    reference,
    volterra,
    zero_order,
)
from cartilage.loads import PiecewiseLinearLoad
from cartilage.moments import A
from cartilage.reference import Grid
from cartilage.site import explorers

M = cases.DEFAULT
M1 = cases.FIRST_ORDER
STEP = StepLoad(1.0)
T = np.linspace(0.0, 2.0, 21)
Z = zero_order.solve(M, STEP, T)
F1 = first_order.solve(M1, STEP, T)
R = reference.solve(M, STEP, [0.0, 1.0], nodes=12)
LAYER = dict(thickness=2e-3, shear_modulus=0.5e6, permeability=1e-15)
GOOD_LAYER = physical.Layer(**LAYER)
JOINT = physical.Joint(layers=(GOOD_LAYER, GOOD_LAYER), radii=((0.04, 0.08), (0.2, -0.3)))
ZERO_TABLES = explorers.zero_order_tables(dict(explorers.ZERO_ORDER_GRID, chi=np.array([0.0, 1.0]),
                                               t=np.array([0.0, 3.0])))
FIRST_TABLES = explorers.load_first_order()


def layer(**changes):
    return physical.Layer(**(LAYER | changes))


def joint(radii=((0.04, 0.08), (0.2, -0.3)), layers=(GOOD_LAYER, GOOD_LAYER)):
    return physical.Joint(layers=layers, radii=radii)

BAD = [
    # ContactModel: types, ranges, non-finite values
    ("model-e1-string", lambda: ContactModel("0.6", 0.8, 2, 1), TypeError, "e1"),
    ("model-e1-complex", lambda: ContactModel(0.6 + 1j, 0.8, 2, 1), TypeError, "e1"),
    ("model-e1-bool", lambda: ContactModel(True, 0.8, 2, 1), TypeError, "e1"),
    ("model-e1-none", lambda: ContactModel(None, 0.8, 2, 1), TypeError, "e1"),
    ("model-e1-array", lambda: ContactModel(np.array([0.5, 0.6]), 0.8, 2, 1), TypeError, "e1"),
    ("model-e1-zero", lambda: ContactModel(0.0, 0.8, 2, 1), ValueError, "e1"),
    ("model-e1-tiny", lambda: ContactModel(1e-300, 0.8, 2, 1), ValueError, "e1"),
    ("model-e1-above-one", lambda: ContactModel(1.2, 0.8, 2, 1), ValueError, "e1 = 1.2"),
    ("model-e1-nan", lambda: ContactModel(math.nan, 0.8, 2, 1), ValueError, "finite"),
    ("model-e2-zero", lambda: ContactModel(0.6, 0.0, 2, 1), ValueError, "e2"),
    ("model-e2-inf", lambda: ContactModel(0.6, math.inf, 2, 1), ValueError, "e2"),
    ("model-mu-negative", lambda: ContactModel(0.6, 0.8, -1.0, 1), ValueError, "mu"),
    ("model-mu-huge", lambda: ContactModel(0.6, 0.8, 1e308, 1), ValueError, "mu"),
    ("model-chi-negative", lambda: ContactModel(0.6, 0.8, 2, -0.5), ValueError, "chi"),
    ("model-chi-nan", lambda: ContactModel(0.6, 0.8, 2, np.float64("nan")), ValueError, "chi"),
    ("model-eps-inf", lambda: ContactModel(0.6, 0.8, 2, 1, math.inf), ValueError, "eps"),
    ("model-eps-list", lambda: ContactModel(0.6, 0.8, 2, 1, [0.1]), TypeError, "eps"),
    # loads: construction
    ("step-string", lambda: StepLoad("1"), TypeError, "F0"),
    ("step-complex", lambda: StepLoad(1 + 1j), TypeError, "F0"),
    ("step-zero", lambda: StepLoad(0.0), ValueError, "F0"),
    ("step-negative", lambda: StepLoad(-2.0), ValueError, "F0 = -2.0"),
    ("step-nan", lambda: StepLoad(math.nan), ValueError, "F0"),
    ("step-huge", lambda: StepLoad(1e300), ValueError, "F0"),
    ("step-subnormal", lambda: StepLoad(1e-308), ValueError, "F0"),
    ("tabulated-subnormal", lambda: TabulatedLoad([0, 1], [0, 1e-308]), ValueError, "F"),
    ("ramp-rate-zero", lambda: RampLoad(0.0), ValueError, "rate"),
    ("ramp-rate-string", lambda: RampLoad("fast"), TypeError, "rate"),
    ("ramp-hold-negative", lambda: RampLoad(1.0, t_hold=-1.0), ValueError, "t_hold"),
    ("ramp-hold-inf", lambda: RampLoad(1.0, t_hold=math.inf), ValueError, "t_hold"),
    ("tabulated-empty", lambda: TabulatedLoad([], []), ValueError, "at least one node"),
    ("tabulated-strings", lambda: TabulatedLoad(["0", "1"], [0, 1]), TypeError, "t"),
    ("tabulated-complex", lambda: TabulatedLoad([0, 1], [0, 1j]), TypeError, "F"),
    ("tabulated-ragged", lambda: TabulatedLoad([0, [1, 2]], [0, 1]), TypeError, "t"),
    ("tabulated-lengths", lambda: TabulatedLoad([0, 1], [0]), ValueError, "equal length"),
    ("tabulated-start", lambda: TabulatedLoad([0.5, 1], [0, 1]), ValueError, "t = 0"),
    ("tabulated-repeated-time", lambda: TabulatedLoad([0, 1, 1], [0, 1, 2]), ValueError, "t[2] = 1.0 <= t[1] = 1.0"),
    ("tabulated-decreasing", lambda: TabulatedLoad([0, 1, 2], [0, 1, 0.5]), ValueError, "decreases at t = 2.0"),
    ("tabulated-negative", lambda: TabulatedLoad([0, 1], [-1, 0]), ValueError, "F(t=0.0) = -1.0"),
    ("tabulated-nan", lambda: TabulatedLoad([0, 1], [0, math.nan]), ValueError, "F"),
    ("piecewise-tail-negative", lambda: PiecewiseLinearLoad([0.0], [1.0], tail_slope=-1.0), ValueError, "tail_slope"),
    ("piecewise-tail-string", lambda: PiecewiseLinearLoad([0.0], [1.0], tail_slope="0"), TypeError, "tail_slope"),
    # loads: evaluation
    ("load-call-negative-time", lambda: STEP(-0.1), ValueError, "t"),
    ("load-call-nan", lambda: STEP(math.nan), ValueError, "t"),
    ("load-call-string", lambda: STEP("1"), TypeError, "t"),
    ("load-beyond-table", lambda: TabulatedLoad([0, 1], [0, 1])(1.5), ValueError, "beyond the end"),
    ("load-K-negative-chi", lambda: STEP.K(1.0, -5.0), ValueError, "chi"),
    ("load-K-nan-chi", lambda: STEP.K(1.0, math.nan), ValueError, "chi"),
    ("load-dK-negative-chi", lambda: STEP.dK(1.0, -1.0), ValueError, "chi"),
    ("load-K-inverse-negative-chi", lambda: STEP.K_inverse(2.0, -1.0), ValueError, "chi"),
    ("load-K-inverse-nan", lambda: STEP.K_inverse(math.nan, 1.0), ValueError, "y"),
    # volterra
    ("K-grid-not-from-zero", lambda: volterra.K(np.ones(3), [1.0, 2.0, 3.0], 1.0), ValueError, "t = 0"),
    ("K-grid-decreasing", lambda: volterra.K(np.ones(3), [0.0, 2.0, 1.0], 1.0), ValueError, "strictly increasing"),
    ("K-rows", lambda: volterra.K(np.ones(4), T[:5], 1.0), ValueError, "rows"),
    ("K-chi-negative", lambda: volterra.K(np.ones(5), T[:5], -1.0), ValueError, "chi"),
    ("K-y-nan", lambda: volterra.K(np.array([1.0, math.nan]), [0.0, 1.0], 1.0), ValueError, "y"),
    ("K-y-string", lambda: volterra.K(np.array(["a", "b"]), [0.0, 1.0], 1.0), TypeError, "y"),
    ("K-inv-chi-inf", lambda: volterra.K_inv(np.ones(5), T[:5], math.inf), ValueError, "chi"),
    ("K-inv-Y-complex", lambda: volterra.K_inv(np.ones(2) * 1j, [0.0, 1.0], 1.0), TypeError, "Y"),
    ("K-inv-weights-chi-zero", lambda: volterra.K_inv_weights(T, 0.0), ValueError, "chi > 0"),
    # moments
    ("A-k-negative", lambda: A(-1, 0, 1.0, 1.0, 0.5, 0.5), ValueError, "k"),
    ("A-l-float", lambda: A(0, 1.5, 1.0, 1.0, 0.5, 0.5), TypeError, "l"),
    ("A-k-bool", lambda: A(True, 0, 1.0, 1.0, 0.5, 0.5), TypeError, "k"),
    ("A-order-too-high", lambda: A(40, 40, 1.0, 1.0, 0.5, 0.5), ValueError, "l"),
    ("A-b-negative", lambda: A(0, 0, -1.0, 1.0, 0.5, 0.5), ValueError, "b"),
    ("A-beta-zero", lambda: A(0, 0, 1.0, 0.0, 0.5, 0.5), ValueError, "beta"),
    ("A-b-nan", lambda: A(1, 1, math.nan, 1.0, 0.5, 0.5), ValueError, "b"),
    ("A-e1-nan", lambda: A(1, 1, 1.0, 1.0, math.nan, 0.5), ValueError, "e1"),
    ("A-overflow", lambda: A(60, 0, 10.0, 0.01, 0.6, 0.8), OverflowError, "overflows"),
    ("A-e2-string", lambda: A(1, 1, 1.0, 1.0, 0.5, "x"), TypeError, "e2"),
    # zero order
    ("zero-model-dict", lambda: zero_order.solve({"e1": 0.5}, STEP, T), TypeError, "model"),
    ("zero-load-callable", lambda: zero_order.solve(M, lambda t: 1.0, T), TypeError, "load"),
    ("zero-t-decreasing", lambda: zero_order.solve(M, STEP, [0.0, 2.0, 1.0]), ValueError, "strictly increasing"),
    ("zero-t-negative", lambda: zero_order.solve(M, STEP, [-1.0, 0.0]), ValueError, "t"),
    ("zero-t-empty", lambda: zero_order.solve(M, STEP, []), ValueError, "non-empty"),
    ("zero-t-nan", lambda: zero_order.solve(M, STEP, [0.0, math.nan]), ValueError, "t"),
    ("zero-t-2d", lambda: zero_order.solve(M, STEP, [[0.0, 1.0]]), ValueError, "1-D"),
    ("zero-t-beyond-table", lambda: zero_order.solve(M, TabulatedLoad([0, 1], [0, 1]), [0.5, 2.0]), ValueError,
     "beyond the end"),
    ("zero-t-huge", lambda: Z.pressure(0.0, 0.0, t=[1e300]), ValueError, "chi t"),
    ("zero-t-subnormal", lambda: Z.pressure(0.0, 0.0, t=[5e-324]), ValueError, "subnormal"),
    ("zero-beta0-above-one", lambda: zero_order.beta0(1.5), ValueError, "e1"),
    ("zero-beta0-nan", lambda: zero_order.beta0(math.nan), ValueError, "e1"),
    ("zero-b0-negative-KF", lambda: zero_order.b0_from_KF(-1.0, M), ValueError, "KF"),
    ("zero-b0-model", lambda: zero_order.b0_from_KF(1.0, "model"), TypeError, "model"),
    ("zero-eta0-negative-b", lambda: zero_order.eta0(-1.0, M), ValueError, "b"),
    ("zero-delta0-nan", lambda: zero_order.delta0(math.nan, M), ValueError, "b"),
    ("zero-pressure-nan", lambda: Z.pressure(math.nan, 0.0), ValueError, "x1"),
    ("zero-pressure-string", lambda: Z.pressure("0", 0.0), TypeError, "x1"),
    ("zero-pressure-shapes", lambda: Z.pressure(np.ones(3), np.ones(4)), ValueError, "broadcast"),
    ("zero-pressure-memory", lambda: Z.pressure(np.zeros(10**6), 0.0, t=np.linspace(0, 1, 10**3)), MemoryError,
     "GiB"),
    ("zero-t-star-nan", lambda: Z.t_star(math.nan, 0.0), ValueError, "x1"),
    ("zero-in-zone-inf", lambda: Z.in_zone(0.0, math.inf), ValueError, "x2"),
    ("zero-force-nodes-zero", lambda: Z.force(nodes=0), ValueError, "nodes"),
    ("zero-force-nodes-float", lambda: Z.force(nodes=2.5), TypeError, "nodes"),
    # first order
    ("first-t-not-from-zero", lambda: first_order.solve(M1, STEP, [0.5, 1.0]), ValueError, "t = 0"),
    ("first-method-unknown", lambda: first_order.solve(M1, STEP, T, method="newton"), ValueError, "method"),
    ("first-method-type", lambda: first_order.solve(M1, STEP, T, method=1), TypeError, "method"),
    ("first-tol-zero", lambda: first_order.solve(M1, STEP, T, tol=0), ValueError, "tol"),
    ("first-tol-nan", lambda: first_order.solve(M1, STEP, T, tol=math.nan), ValueError, "tol"),
    ("first-tol-one", lambda: first_order.solve(M1, STEP, T, tol=1.0), ValueError, "tol"),
    ("first-max-iter-zero", lambda: first_order.solve(M1, STEP, T, max_iter=0), ValueError, "max_iter"),
    ("first-max-iter-float", lambda: first_order.solve(M1, STEP, T, max_iter=5.0), TypeError, "max_iter"),
    ("first-unbounded-zone", lambda: first_order.solve(ContactModel(0.6, 0.8, 2, 1, 0.8), STEP, T),
     first_order.ValidityError, "unbounded"),
    ("first-no-admissible", lambda: first_order.solve(ContactModel(0.6, 0.8, 2, 1, -1.0), STEP, T),
     first_order.ValidityError, "admissible"),
    ("first-not-converged", lambda: first_order.solve(M1, STEP, T, max_iter=1), first_order.ConvergenceError,
     "did not converge"),
    ("first-pressure-off-grid", lambda: F1.pressure(0.0, 0.0, t=[0.0123]), ValueError, "grid"),
    ("first-pressure-nan", lambda: F1.pressure(math.nan, 0.0), ValueError, "x1"),
    ("first-pressure-t-nan", lambda: F1.pressure(0.0, 0.0, t=[math.nan]), ValueError, "t"),
    ("first-boundary-zero", lambda: F1.boundary(0), ValueError, "n"),
    ("first-boundary-float", lambda: F1.boundary(10.5), TypeError, "n"),
    ("first-force-n-r-zero", lambda: F1.force(n_r=0), ValueError, "n_r"),
    ("first-force-n-psi", lambda: F1.force(n_psi=2), ValueError, "n_psi"),
    ("first-moment-negative", lambda: F1.moment(-1, 0), ValueError, "k"),
    ("first-polynomial-inf", lambda: F1.polynomial(0.0, math.inf), ValueError, "x2"),
    ("first-consistency-type", lambda: first_order.consistency(Z), TypeError, "sol"),
    ("first-residual-outside", lambda: first_order.eqfp_residual(F1, 2.0 * F1.b[-1], 0.0, -1), ValueError,
     "inside"),
    ("first-residual-k", lambda: first_order.eqfp_residual(F1, 0.0, 0.0, 100), ValueError, "k"),
    ("first-residual-h", lambda: first_order.eqfp_residual(F1, 0.0, 0.0, 0, h=0.0), ValueError, "h"),
    ("first-residual-nan", lambda: first_order.eqfp_residual(F1, math.nan, 0.0, 0), ValueError, "x1"),
    # reference
    ("grid-h-zero", lambda: Grid(20, 20, 0.0, 0.0), ValueError, "h1"),
    ("grid-h-nan", lambda: Grid(20, 20, math.nan, 0.1), ValueError, "h1"),
    ("grid-n-zero", lambda: Grid(0, 20, 0.1, 0.1), ValueError, "n1"),
    ("grid-n-float", lambda: Grid(20.5, 20, 0.1, 0.1), TypeError, "n1"),
    ("grid-n2-string", lambda: Grid(20, "20", 0.1, 0.1), TypeError, "n2"),
    ("ref-zero-load", lambda: reference.solve(M, TabulatedLoad([0, 1], [0, 0]), [0.0, 1.0]), ValueError, "zero"),
    ("ref-ramp-at-zero", lambda: reference.solve(M, RampLoad(1.0), [0.0]), ValueError, "zero"),
    ("ref-zero-load-grid", lambda: reference.solve(M, TabulatedLoad([0, 1], [0, 0]), [0.0], grid=Grid(8, 8, .1, .1)),
     ValueError, "zero"),
    ("ref-nodes-small", lambda: reference.solve(M, STEP, T, nodes=2), ValueError, "nodes"),
    ("ref-nodes-float", lambda: reference.solve(M, STEP, T, nodes=40.0), TypeError, "nodes"),
    ("ref-nodes-huge", lambda: reference.solve(M, STEP, T, nodes=10**6), MemoryError, "GiB"),
    ("ref-max-iter-zero", lambda: reference.solve(M, STEP, T, max_iter=0), ValueError, "max_iter"),
    ("ref-grid-type", lambda: reference.solve(M, STEP, T, grid=(10, 10, 0.1, 0.1)), TypeError, "grid"),
    ("ref-grow-type", lambda: reference.solve(M, STEP, T, grow="yes"), TypeError, "grow"),
    ("ref-t-not-from-zero", lambda: reference.solve(M, STEP, [1.0, 2.0]), ValueError, "t = 0"),
    ("ref-model-none", lambda: reference.solve(None, STEP, T), TypeError, "model"),
    ("ref-domain", lambda: reference.solve(M, STEP, [0.0], grid=Grid(8, 10, 0.1, 0.1), grow=False),
     reference.DomainError, "edge"),
    ("ref-not-converged", lambda: reference.solve(M1, STEP, [0.0, 1.0], nodes=12, max_iter=1),
     reference.ConvergenceError, "did not converge"),
    ("ref-boundary-k", lambda: R.boundary(5), ValueError, "k"),
    ("ref-radius-phi", lambda: R.radius(0, 2.0), ValueError, "phi"),
    ("ref-moment-n-phi", lambda: R.moment_at(0, 0, 0, n_phi=0), ValueError, "n_phi"),
    ("ref-integrate-shape", lambda: R.integrate(np.ones((3, 3))), ValueError, "shape"),
    # physical
    ("layer-thickness-zero", lambda: layer(thickness=0.0), ValueError, "thickness"),
    ("layer-thickness-negative", lambda: layer(thickness=-1e-3), ValueError, "thickness"),
    ("layer-thickness-string", lambda: layer(thickness="2 mm"), TypeError, "thickness"),
    ("layer-modulus-zero", lambda: layer(shear_modulus=0.0), ValueError, "shear_modulus"),
    ("layer-modulus-nan", lambda: layer(shear_modulus=math.nan), ValueError, "shear_modulus"),
    ("layer-permeability-negative", lambda: layer(permeability=-1e-15), ValueError, "permeability"),
    ("layer-permeability-missing", lambda: physical.Layer(thickness=2e-3, shear_modulus=0.5e6), ValueError,
     "permeability"),
    ("layer-no-modulus", lambda: physical.Layer(thickness=2e-3, permeability=1e-15), ValueError, "shear_modulus"),
    ("layer-poisson-half", lambda: physical.Layer(thickness=2e-3, permeability=1e-15, aggregate_modulus=1e6,
                                                  poisson_ratio=0.5), ValueError, "poisson_ratio"),
    ("layer-poisson-below", lambda: physical.Layer(thickness=2e-3, permeability=1e-15, aggregate_modulus=1e6,
                                                   poisson_ratio=-1.5), ValueError, "poisson_ratio"),
    ("layer-aggregate-alone", lambda: physical.Layer(thickness=2e-3, permeability=1e-15, aggregate_modulus=1e6),
     ValueError, "aggregate_modulus"),
    ("layer-lame-too-large", lambda: physical.Layer(thickness=2e-3, permeability=1e-15, aggregate_modulus=1e6,
                                                    lame_lambda=2e6), ValueError, "shear_modulus"),
    ("layer-conflicting", lambda: physical.Layer(thickness=2e-3, permeability=1e-15, shear_modulus=1e6,
                                                 youngs_modulus=1e6, poisson_ratio=0.2), ValueError, "disagrees"),
    ("layer-rigid-permeable", lambda: layer(shear_modulus=math.inf), ValueError, "permeability"),
    ("joint-radius-zero", lambda: joint(radii=((0.0, 0.08), (0.2, -0.3))), ValueError, "R1^(1)"),
    ("joint-radius-string", lambda: joint(radii=((0.04, "8 cm"), (0.2, -0.3))), TypeError, "R2^(1)"),
    ("joint-A-not-positive", lambda: joint(radii=((0.04, 0.08), (-0.03, -0.3))), ValueError, "A"),
    ("joint-B-not-positive", lambda: joint(radii=((0.04, 0.08), (0.2, -0.05))), ValueError, "B"),
    ("joint-both-flat", lambda: joint(radii=((math.inf, 0.08), (math.inf, -0.3))), ValueError, "A"),
    ("joint-radii-shape", lambda: joint(radii=(0.04, 0.08)), TypeError, "radii"),
    ("joint-layers-type", lambda: joint(layers=(LAYER, LAYER)), TypeError, "layers"),
    ("solve-load-number", lambda: physical.solve(JOINT, 600.0, [0.0]), TypeError, "load"),
    ("solve-order", lambda: physical.solve(JOINT, StepLoad(600.0), [0.0], order=2), ValueError, "order"),
    ("solve-order-true", lambda: physical.solve(JOINT, StepLoad(600.0), [0.0], order=True), ValueError, "order = True"),
    ("solve-order-float", lambda: physical.solve(JOINT, StepLoad(600.0), [0.0], order=1.0), ValueError, "order = 1.0"),
    ("solve-zero-load", lambda: physical.solve(JOINT, TabulatedLoad([0.0, 5.0], [0.0, 0.0]), [0.0]), ValueError,
     "zero at every time"),
    ("joint-two-rigid", lambda: joint(layers=(physical.Layer.rigid(), physical.Layer.rigid())), ValueError,
     "both layers are rigid"),
    ("layer-modulus-array", lambda: layer(shear_modulus=np.array([1e6, 2e6])), TypeError, "shear_modulus"),
    ("layer-thickness-array", lambda: layer(thickness=np.array([1e-3, 2e-3])), TypeError, "thickness"),
    ("joint-radius-array", lambda: joint(radii=((np.array([0.04, 0.05]), 0.08), (0.2, -0.3))), TypeError, "R1^(1)"),
    ("solve-joint", lambda: physical.solve("knee", StepLoad(600.0), [0.0]), TypeError, "joint"),
    ("solve-t-negative", lambda: physical.solve(JOINT, StepLoad(600.0), [-1.0]), ValueError, "t"),
    ("solve-e2-not-representable", lambda: physical.solve(
        joint(radii=((0.04, -0.05), (math.inf, 0.03)), layers=(layer(thickness=3e-3, shear_modulus=0.3e6),
                                                                layer(thickness=1e-3, shear_modulus=1e6))),
        StepLoad(600.0), [0.0], order=1, kinematics="as printed"), ValueError, "B~/A~"),
    ("solve-kinematics", lambda: physical.solve(JOINT, StepLoad(600.0), [0.0], order=1, kinematics="sideways"),
     ValueError, "kinematics = 'sideways'"),
    # the explorers: a view off the slider grid, an unknown explorer, a figure function that fails
    ("explorer-zero-off-grid", lambda: explorers.zero_order_view(ZERO_TABLES, 0.6, 1.1, "step", 3.0), ValueError,
     "chi = 1.1"),
    ("explorer-zero-load", lambda: explorers.zero_order_view(ZERO_TABLES, 0.6, 1.0, "impulse", 3.0), ValueError,
     "load"),
    ("explorer-zero-t-string", lambda: explorers.zero_order_view(ZERO_TABLES, 0.6, 1.0, "step", "3"), TypeError, "t"),
    ("explorer-first-off-grid", lambda: explorers.first_order_view(FIRST_TABLES, 0.05, 0.6, 0.8, 3.0), ValueError,
     "e2 = 0.8"),
    ("explorer-first-t-nan", lambda: explorers.first_order_view(FIRST_TABLES, 0.05, 0.6, 0.75, math.nan),
     ValueError, "t"),
    ("explorer-live-name", lambda: explorers.live("second-order"), ValueError, "name"),
]


@pytest.mark.parametrize("call, error, word", [row[1:] for row in BAD], ids=[row[0] for row in BAD])
def test_bad_input_is_rejected_clearly(call, error, word):
    with pytest.raises(error) as info:
        call()
    assert word in str(info.value)


GOOD = [
    ("model-numpy-int", lambda: ContactModel(0.6, 0.8, np.int64(2), 1).mu == 2.0),
    ("model-numpy-float32", lambda: ContactModel(np.float32(0.5), 0.8, 2, 1).e1 == 0.5),
    ("model-0d-array", lambda: ContactModel(np.array(0.6), 0.8, 2.0, np.array(1)).chi == 1.0),
    ("model-edges", lambda: ContactModel(1e-6, 1e6, 1e-12, 0.0, -1e6).e1 == 1e-6),
    ("step-numpy", lambda: StepLoad(np.float64(2.0)).F0 == 2.0),
    ("ramp-0d", lambda: RampLoad(np.array(0.5), t_hold=np.int32(2)).t_hold == 2.0),
    ("tabulated-one-node", lambda: TabulatedLoad([0.0], [1.0])(0.0) == 1.0),
    ("tabulated-object-array", lambda: TabulatedLoad(np.array([0, 1], dtype=object), [0, 1])(1.0) == 1.0),
    ("A-numpy-orders", lambda: A(np.int64(1), np.int32(0), 1.0, 1.0, 0.5, 0.5) > 0),
    ("zero-scalar-time", lambda: zero_order.solve(M, STEP, 3.0).t.shape == (1,)),
    ("zero-tiny-e1", lambda: np.isfinite(zero_order.solve(ContactModel(1e-6, 1.0, 2, 1), STEP, [0.0, 1.0]).b).all()),
    ("zero-big-mu", lambda: zero_order.solve(ContactModel(0.6, 0.8, 1e12, 1), STEP, [1.0]).b[0] > 0),
    ("first-numpy-controls", lambda: first_order.solve(M1, STEP, T, tol=np.float64(1e-9), max_iter=np.int64(20))
     .t.size == T.size),
    ("ref-numpy-nodes", lambda: reference.solve(M, STEP, [0.0], nodes=np.int64(12)).grid.n1 > 12),
]


@pytest.mark.parametrize("call", [row[1] for row in GOOD], ids=[row[0] for row in GOOD])
def test_valid_input_is_accepted(call):
    assert call()


def test_the_table_is_large_enough():
    assert len(BAD) >= 60


DUPLICATED = [0.0, 1.0, 1.0, 2.0]


@pytest.mark.parametrize("solve", [
    lambda t: zero_order.solve(cases.DEFAULT, StepLoad(1.0), t),
    lambda t: first_order.solve(cases.FIRST_ORDER, StepLoad(1.0), t),
    lambda t: reference.solve(cases.DEFAULT, StepLoad(1.0), t, nodes=8),
    lambda t: physical.solve(physical.Joint(
        layers=(physical.Layer(thickness=2e-3, shear_modulus=5e5, permeability=1e-15),) * 2,
        radii=((0.03, 0.05), (0.04, 0.06))), StepLoad(500.0), t),
], ids=["zero order", "first order", "reference", "physical"])
def test_a_time_given_twice_is_refused(solve):
    """t = [0, 1, 1, 2]: a repeated time is refused by name, with its index, at every entry point."""
    with pytest.raises(ValueError, match=r"t must be strictly increasing: t\[2\] = 1.0 <= t\[1\] = 1.0"):
        solve(DUPLICATED)
