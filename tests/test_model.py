"""ContactModel: the dimensionless parameters of EqFP_new, validated on construction."""

import dataclasses
import math

import pytest

from cartilage import ContactModel


def test_valid_model_is_frozen_and_stores_floats():
    m = ContactModel(e1=1, e2=0.5, mu=2, chi=0, eps=-0.1)
    assert (m.e1, m.e2, m.mu, m.chi, m.eps) == (1.0, 0.5, 2.0, 0.0, -0.1)
    assert isinstance(m.e1, float)
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.e1 = 0.5


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(e1=0.0), r"e1 = 0.0 is outside its valid range: e1 must be in \(0, 1\]"),
        (dict(e1=1.2), r"e1 = 1.2 is outside its valid range: e1 must be in \(0, 1\]"),
        (dict(e1=-0.3), r"e1 = -0.3 is outside"),
        (dict(e2=0.0), r"e2 = 0.0 is outside its valid range: e2 must be > 0"),
        (dict(mu=-1.0), r"mu = -1.0 is outside its valid range: mu must be > 0"),
        (dict(chi=-0.5), r"chi = -0.5 is outside its valid range: chi must be >= 0"),
        (dict(eps=math.inf), r"eps = inf is outside its valid range: eps must be finite"),
        (dict(mu=math.nan), r"mu = nan is outside its valid range: mu must be finite"),
    ],
)
def test_invalid_parameters_raise_with_name_and_range(kwargs, message):
    params = dict(e1=0.5, e2=0.5, mu=1.0, chi=1.0, eps=0.0) | kwargs
    with pytest.raises(ValueError, match=message):
        ContactModel(**params)


def test_non_numbers_are_rejected():
    with pytest.raises(TypeError, match="e2 must be a real number"):
        ContactModel(e1=0.5, e2="0.5", mu=1.0, chi=1.0)
    with pytest.raises(TypeError, match="e1 must be a real number"):
        ContactModel(e1=True, e2=0.5, mu=1.0, chi=1.0)


def test_gap_functions_Psi_Eq():
    m = ContactModel(e1=0.5, e2=0.25, mu=1.0, chi=1.0)
    assert m.Psi1(2.0, 4.0) == 4.0 + 0.25 * 16.0
    assert m.Psi2(2.0, 4.0) == 4.0 + 0.0625 * 16.0
