"""Property tests (hypothesis) of the zero-order identities over the valid parameter ranges."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad

from cartilage import ContactModel, RampLoad, StepLoad, zero_order
from cartilage.moments import A

e1s = st.floats(0.02, 1.0)
e2s = st.floats(0.05, 3.0)
mus = st.floats(0.1, 20.0)
chis = st.floats(0.0, 5.0)
forces = st.floats(0.01, 10.0)
times = st.floats(0.0, 10.0)


@given(e1s)
def test_beta0_is_the_root_of_beta_0_in_0_1(e1):
    be = zero_order.beta0(e1)
    assert 0 < be <= 1
    assert abs(3 * be**4 + (1 - e1**2) * be**2 - 3 * e1**2) < 1e-14


@given(e1s, e2s, mus, chis, forces, times)
def test_a_0_0_and_delta_0_0_from_the_moments(e1, e2, mu, chi, F0, t):
    model = ContactModel(e1, e2, mu, chi)
    sol = zero_order.solve(model, StepLoad(F0), [t])
    b, be, d = sol.b[0], sol.beta[0], sol.delta[0]
    assert np.isclose(d, A(1, 0, b, be, e1, e2) / A(0, 0, b, be, e1, e2), rtol=1e-12)  # delta_0(0)
    rhs = mu * (A(1, 1, b, be, e1, e2) - d * A(0, 1, b, be, e1, e2))
    assert np.isclose(2 * (1 + e2**2) * sol.KF[0], rhs, rtol=1e-10)  # a_0(0)


@given(e1s, mus, chis, forces, st.floats(0.1, 10.0), st.sampled_from(["step", "ramp"]))
def test_equilibrium_and_positivity(e1, mu, chi, F, t, kind):
    model = ContactModel(e1, 1.0, mu, chi)
    load = StepLoad(F) if kind == "step" else RampLoad(F, t_hold=5.0)
    sol = zero_order.solve(model, load, [t])
    b2 = sol.b[0] ** 2
    s = np.linspace(0, b2, 201)
    P = sol.pressure(np.sqrt(s), 0.0)[0]
    assert P.min() >= -1e-13 * P.max()
    kinks = [float(zero_order.b0_from_KF(load.K(q, chi), model)) ** 2 for q in [0.0, *load.breakpoints]]
    force = np.pi / sol.beta[0] * quad(lambda v: sol.pressure(np.sqrt(v), 0.0)[0], 0.0, b2,
                                       points=[q for q in kinks if 0 < q < b2] or None, epsabs=0, epsrel=1e-11)[0]
    assert np.isclose(force, float(load(t)), rtol=1e-9)
