"""Validation of what every solver takes: a model, a load and a time grid (one place, one message each)."""

from __future__ import annotations

import numpy as np

from .loads import PiecewiseLinearLoad
from .model import ContactModel

__all__ = ["times", "check"]


def times(t, from_zero: bool = False) -> np.ndarray:
    """A non-empty, strictly increasing 1-D array of finite times >= 0 (starting at 0 if ``from_zero``)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if t.ndim != 1 or t.size == 0:
        raise ValueError("t must be a non-empty 1-D array of times")
    if np.any(~np.isfinite(t)) or np.any(t < 0):
        raise ValueError("t is outside its valid range: times must be finite and >= 0")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t must be strictly increasing")
    if from_zero and t[0] != 0.0:
        raise ValueError("t must be a time grid starting at t = 0 (the memory integrals start there)")
    return t


def check(model, load, t, from_zero: bool = False) -> np.ndarray:
    """Type checks of model and load, then :func:`times`."""
    if not isinstance(model, ContactModel):
        raise TypeError("model must be a cartilage.ContactModel")
    if not isinstance(load, PiecewiseLinearLoad):
        raise TypeError("load must be a cartilage.loads load (StepLoad, RampLoad, TabulatedLoad)")
    return times(t, from_zero)
