"""The stored verification runs (book/data) are what the code computes, and what the chapter asserts."""

import numpy as np
import pytest

from cartilage import verification


@pytest.fixture(scope="module")
def stored():
    return verification.load(verification.DATA_DIR)


def test_inputs_are_recorded(stored):
    _, inputs = stored
    assert inputs["settings"] == verification.SETTINGS
    assert inputs["eps"] == list(verification.EPS)
    assert inputs["command"] == verification.COMMAND


def test_a_stored_case_is_recomputed_exactly(stored):
    """Same code, same inputs: the stored run is reproduced (else regenerate with the recorded command)."""
    data, _ = stored
    e1, e2 = verification.CASES["e1=0.6, e2=0.8"]
    fresh = verification.run_case(e1, e2, verification.LOADS["step"], 0.04)
    for key, value in fresh.items():
        np.testing.assert_allclose(value, data["e1=0.6, e2=0.8|step|0.04"][key], rtol=1e-9, atol=1e-12)


def test_a_coarse_recomputation_agrees_within_the_discretisation_error(stored):
    """Half the nodes and half the steps: the eps-increment of delta moves by less than 2 % of itself."""
    data, _ = stored
    settings = dict(verification.SETTINGS, nodes=24, steps=20)
    e1, e2 = verification.CASES["e1=0.6, e2=0.8"]
    coarse0 = verification.run_case(e1, e2, verification.LOADS["ramp"], 0.0, settings)
    coarse = verification.run_case(e1, e2, verification.LOADS["ramp"], 0.04, settings)
    fine0, fine = data["e1=0.6, e2=0.8|ramp|0"], data["e1=0.6, e2=0.8|ramp|0.04"]
    increment_coarse = coarse["ref_delta"][-1] - coarse0["ref_delta"][-1]
    increment_fine = fine["ref_delta"][-1] - fine0["ref_delta"][-1]
    assert increment_coarse == pytest.approx(increment_fine, rel=2e-2)


@pytest.mark.parametrize("case", list(verification.CASES))
def test_measured_orders_in_eps(stored, case):
    """The chapter's conclusions: zero order errs like eps; first order like eps^2 just after a step load and like
    eps (with a small constant: the theta approximation) once the zone has grown."""
    data, _ = stored
    eps, e0, e1 = verification.errors(data, case, "step", "delta", 1)
    assert verification.slope(eps, e0) == pytest.approx(1.0, abs=0.05)
    assert verification.slope(eps, e1) == pytest.approx(2.0, abs=0.15)
    for load in ["step", "ramp"]:
        eps, e0, e1 = verification.errors(data, case, load, "delta", -1)
        assert verification.slope(eps, e0) == pytest.approx(1.0, abs=0.05)
        assert 0.95 < verification.slope(eps, e1) < 1.2
        assert np.all(e1 / e0 < 0.1)  # first order stays an order of magnitude better than zero order
