"""The explorers' numbers: every view computed by the library before the reader moves a slider.

* **zero order** (Section 4.1, ``P_0_fin2``): e1, chi, load history, t. The zero-order pressure depends on x
  only through ``s = x1^2 + beta0^2 x2^2`` and on e1 only through two factors (derivation below), so the tables
  hold ``P`` for e1 = 1 over (chi, load, t, rho = sqrt(s)/b0) and, per e1, the factors; the view at any slider
  setting is exact to the storage precision (float32). :func:`zero_order_view` is the same lookup in Python
  and ``tests/test_explorers.py`` checks it against :func:`cartilage.zero_order.solve` directly;
* **first order** (Section 4.2): eps, e1, e2, t under a step load; one :func:`cartilage.first_order.solve` per
  (eps, e1, e2), the contour and the pressure along both axes at every slider time, and, where the first-order
  solution leaves its validity, the library's own message. The runs take about a minute, so they are stored in
  ``book/data/explorer-first-order.npz`` (inputs and messages in ``explorer-first-order.json``; the data set
  "explorer-first-order", regenerated with ``python -m cartilage data explorer-first-order``);
* **physical units** (Section 2): twelve sliders cannot be tabulated, but the view is the zero-order closed form
  (:func:`cartilage.symbolic.physical_zero_order`); :func:`physical_values` evaluates it as the browser does.

Why e1 enters the zero-order pressure through two factors: with ``kappa = mu pi / (12 beta0 (3 + beta0^2))`` and
``C = mu / (4 (3 + beta0^2))``, ``b0^2 = (K F / kappa)^(1/3)`` and ``p = K P = C (b0^2 - s)^2_+``, and K^{-1}
depends on chi only. With ``lambda = (kappa(1) / kappa(e1))^(1/3)`` every ``b0^2`` is lambda times that of
e1 = 1 at the same time, so ``P_e1(s, t) = (C(e1) / C(1)) lambda^2 P_1(s / lambda, t)``: lengths along x1 scale by
sqrt(lambda), pressures by ``C(e1) lambda^2 / C(1)``, and the approach ``delta0 = (1 + beta0^2)/(3 + beta0^2) b0^2``
follows from b0.
"""

from __future__ import annotations

import warnings

import numpy as np

from ... import first_order, inputs, physical, store, symbolic, zero_order, zone
from ...first_order import AccuracyWarning, ConvergenceError
from ...loads import StepLoad
from ...model import ContactModel
from ...zone import ValidityError
from ..sliders import FIRST_ORDER_GRID, LOADS, PHYSICAL_UNITS, ZERO_ORDER_GRID, axis, defaults

__all__ = ["zero_order_tables", "zero_order_view", "first_order_tables", "first_order_view", "first_order_counts",
           "save_first_order", "load_first_order", "physical_values", "STATUS", "PHYSICAL_LIMIT_STEPS", "DATASET",
           "PHYSICAL_FIRST_ORDER_GRID", "PHYSICAL_SCALARS", "physical_first_order_tables", "physical_first_order_view",
           "save_physical_first_order", "load_physical_first_order", "PHYSICAL_DATASET"]

_FIRST_ORDER_FILE = "explorer-first-order"


def _index(name, grid, value):
    """The index of a slider value on its grid; ValueError naming the grid otherwise."""
    value = inputs.number(name, value, f"one of the explorer's values {list(grid)}")
    k = int(np.argmin(np.abs(np.asarray(grid) - value)))
    if abs(grid[k] - value) > 1e-9 * max(1.0, abs(value)):
        raise ValueError(f"{name} = {value!r} is not one of the explorer's values {list(grid)}")
    return k


# --------------------------------------------------------------------------- zero order

def zero_order_tables(grid=ZERO_ORDER_GRID) -> dict:
    """The zero-order explorer's tables (module docstring): arrays keyed by name.

    ``P1[c, l, k, j]``: the pressure of e1 = 1 at ``x1 = rho_j b1[c, l, k]``, x2 = 0, for chi_c, load l, time t_k;
    ``b1[c, l, k]``: its semi-axis; per e1: ``beta`` (beta0), ``length`` (sqrt(lambda): b0(e1) / b0(1)), ``scale``
    (the pressure factor) and ``approach`` (delta0 / b1^2).
    """
    t, rho, mu, F = grid["t"], grid["rho"], grid["mu"], grid["F"]
    P1 = np.zeros((grid["chi"].size, len(grid["load"]), t.size, rho.size))
    b1 = np.zeros(P1.shape[:3])
    for c, chi in enumerate(grid["chi"]):
        for ell, name in enumerate(grid["load"]):
            sol = zero_order.solve(ContactModel(1.0, 1.0, mu, float(chi)), LOADS[name], t)
            b1[c, ell] = sol.b
            for k in range(t.size):
                P1[c, ell, k] = sol.pressure(rho * sol.b[k], 0.0, t=[t[k]])[0]
    e1 = grid["e1"]
    beta = zero_order.beta0(e1)
    reference, any_b = ContactModel(1.0, 1.0, mu, 1.0), 1.0
    # the ratios are the same at every time and load: evaluate them for K F = 1
    length = np.array([zero_order.b0_from_KF(1.0, ContactModel(float(e), 1.0, mu, 1.0))[()] for e in e1])
    length = length / zero_order.b0_from_KF(1.0, reference)[()]
    C = lambda model, b: zero_order.eta0(b, model)[()]  # noqa: E731  C b^4 = eta0
    scale = np.array([C(ContactModel(float(e), 1.0, mu, 1.0), any_b) for e in e1]) / C(reference, any_b) * length**4
    approach = np.array([zero_order.delta0(1.0, ContactModel(float(e), 1.0, mu, 1.0))[()] for e in e1]) * length**2
    return {"e1": e1, "chi": grid["chi"], "t": t, "rho": rho, "P1": P1, "b1": b1, "beta": beta, "length": length,
            "scale": scale, "approach": approach, "load": list(grid["load"]), "mu": mu, "F": F}


def zero_order_view(tables: dict, e1: float, chi: float, load: str, t: float) -> dict:
    """The zero-order view at a slider setting, by the lookup the browser does (:func:`zero_order_static`).

    Returns ``r`` (the points along x1, ``rho b0``), ``P`` (the pressure there; along x2 the same values sit at
    ``r / beta``), ``b``, ``beta``, ``delta``. Values must be on the explorer's grid.
    """
    i = _index("e1", tables["e1"], e1)
    c = _index("chi", tables["chi"], chi)
    if load not in tables["load"]:
        raise ValueError(f"load = {load!r} is not one of {tables['load']}")
    ell = tables["load"].index(load)
    k = _index("t", tables["t"], t)
    b = tables["length"][i] * tables["b1"][c, ell, k]
    return {"r": tables["rho"] * b, "P": tables["scale"][i] * tables["P1"][c, ell, k], "b": b,
            "beta": tables["beta"][i], "delta": tables["approach"][i] * tables["b1"][c, ell, k] ** 2}


# --------------------------------------------------------------------------- first order

#: the scalars stored for every first-order view, in this order
SCALARS = ("b", "beta", "delta", "perturbation", "estimate", "extent")
#: the status of a first-order view: what the explorer says besides drawing it
STATUS = {0: "valid", 1: "doubtful", 2: "outside the model", 3: "not converged"}


def _first_order_run(model, load, grid, times):
    """One first-order run for the slider times ``times`` (a subset of ``grid``): the solution on the longest
    valid prefix of the grid, the number of slider times it covers, and the message of the failure (or "")."""
    def attempt(stop):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", AccuracyWarning)  # the view reports the estimate itself
            return first_order.solve(model, load, grid[grid <= stop + 1e-12])

    try:
        return attempt(times[-1]), times.size, ""
    except (ValidityError, ConvergenceError) as error:
        failure = error
    # the marching solver is causal: the solution on [0, t_k] is the prefix of that on [0, t_max]; find the last
    # slider time up to which it is valid
    sol, covered = None, 0
    for k, stop in enumerate(times):
        try:
            sol, covered = attempt(stop), k + 1
        except (ValidityError, ConvergenceError) as error:
            failure = error
            break
    kind = "not converged" if isinstance(failure, ConvergenceError) else "outside the model"
    return sol, covered, f"{kind}: {failure}"


def first_order_tables(grid=FIRST_ORDER_GRID, progress=None) -> dict:
    """The first-order explorer's views (module docstring): arrays indexed ``[eps, e1, e2, t, ...]``.

    ``R``: the contour's elliptic radius ``sqrt(radius2)`` at the angles ``psi`` of the first quadrant (the contour
    is ``x1 = b R cos(psi)``, ``x2 = b R sin(psi) / beta``, symmetric in both axes); ``P1``, ``P2``: the pressure
    along x1 and x2 at ``x = extent * u`` (u from 0 to 1); ``scalars``: :data:`SCALARS`, that is b, beta, delta,
    the perturbation ``max |eps Q1| / Q0`` on the boundary, the estimated error of the approach
    (``error_estimate``) and extent; ``status`` (:data:`STATUS`) and ``message`` (an index into
    ``messages``, -1 for none). The zero-order views ``Z*`` are indexed ``[e1, t, ...]``.
    """
    times = grid["t"]
    steps = int(round(times[-1] * grid["steps_per_unit"]))
    t_grid = np.union1d(np.linspace(0.0, times[-1], steps + 1), times)
    psi = np.linspace(0.0, 0.5 * np.pi, grid["angles"])
    u = np.linspace(0.0, 1.0, grid["profile"])
    shape = (grid["eps"].size, grid["e1"].size, grid["e2"].size, times.size)
    out = {"R": np.full(shape + (psi.size,), np.nan), "P1": np.full(shape + (u.size,), np.nan),
           "P2": np.full(shape + (u.size,), np.nan), "scalars": np.full(shape + (len(SCALARS),), np.nan),
           "status": np.zeros(shape, dtype=np.int8), "message": np.full(shape[:3], -1, dtype=np.int16),
           "messages": []}
    load = StepLoad(grid["F"])
    for a, eps in enumerate(grid["eps"]):
        for i, e1 in enumerate(grid["e1"]):
            for j, e2 in enumerate(grid["e2"]):
                model = ContactModel(float(e1), float(e2), grid["mu"], grid["chi"], float(eps))
                _store_run(out, (a, i, j), model, *_first_order_run(model, load, t_grid, times), t_grid, times,
                           psi, u)
            if progress:
                progress(f"first-order explorer: eps = {eps:g}, e1 = {e1:g} done")
    return out | _zero_order_views(grid, load, u) | {
        "eps": grid["eps"], "e1": grid["e1"], "e2": grid["e2"], "t": times, "psi": psi, "u": u,
        "settings": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in grid.items()}}


def _store_run(out, index, model, sol, covered, text, t_grid, times, psi, u):
    """One run's views into the tables ``out`` at ``index`` = (eps, e1, e2): the slider times it covers, then its
    failure (status and message) from there on."""
    if text:
        out["message"][index] = len(out["messages"])
        out["messages"].append(text)
        out["status"][index][covered:] = 3 if text.startswith("not converged") else 2
    if sol is None or not covered:
        return
    keep = np.searchsorted(t_grid, times)[:covered]
    beta, B = sol.beta[keep], sol.B[keep]
    R = np.sqrt(zone.radius2(beta, model.eps * sol.A[:, keep], psi))
    b = np.sqrt(B)
    extent = 1.05 * np.maximum(b * R[:, 0], b * R[:, -1] / beta)
    estimate = sol.error_estimate[keep]
    out["R"][index][:covered] = R
    out["scalars"][index][:covered] = np.stack([b, beta, sol.delta[keep], sol.perturbation[keep], estimate, extent],
                                               axis=1)
    for n, k in enumerate(keep):
        x = extent[n] * u
        out["P1"][index][n] = sol.pressure(x, 0.0, t=[t_grid[k]])[0]
        out["P2"][index][n] = sol.pressure(0.0, x, t=[t_grid[k]])[0]
    out["status"][index][:covered] = np.where(estimate > first_order.ACCURACY_WARN, 1, 0)


def _zero_order_views(grid, load, u):
    """The zero-order views the first-order explorer draws beside each run: ``Z`` (b, beta, delta, extent) and the
    pressure along both axes, per e1 and slider time."""
    times = grid["t"]
    Z = np.zeros((grid["e1"].size, times.size, 4))
    ZP1, ZP2 = np.zeros((grid["e1"].size, times.size, u.size)), np.zeros((grid["e1"].size, times.size, u.size))
    for i, e1 in enumerate(grid["e1"]):
        z = zero_order.solve(ContactModel(float(e1), 1.0, grid["mu"], grid["chi"]), load, times)
        extent = 1.05 * z.b / z.beta
        Z[i] = np.stack([z.b, z.beta, z.delta, extent], axis=1)
        for k in range(times.size):
            ZP1[i, k] = z.pressure(extent[k] * u, 0.0, t=[times[k]])[0]
            ZP2[i, k] = z.pressure(0.0, extent[k] * u, t=[times[k]])[0]
    return {"Z": Z, "ZP1": ZP1, "ZP2": ZP2}


def first_order_view(tables: dict, eps: float, e1: float, e2: float, t: float) -> dict:
    """The first-order view at a slider setting, by the browser's lookup: ``x1, x2`` (the contour, closed),
    ``x`` with ``P1``, ``P2`` (pressure along x1 and x2), ``delta``, ``perturbation``, ``estimate`` (the estimated
    error of the approach), ``status``, ``text`` (what
    the view says in words), and the zero-order ``x0``, ``P01``, ``P02``, ``b0``, ``beta0``, ``delta0``."""
    a = _index("eps", tables["eps"], eps)
    i = _index("e1", tables["e1"], e1)
    j = _index("e2", tables["e2"], e2)
    k = _index("t", tables["t"], t)
    b0, beta0, delta0, extent0 = tables["Z"][i, k]
    out = {"x0": extent0 * tables["u"], "P01": tables["ZP1"][i, k], "P02": tables["ZP2"][i, k], "b0": b0,
           "beta0": beta0, "delta0": delta0, "status": STATUS[int(tables["status"][a, i, j, k])]}
    m = int(tables["message"][a, i, j])
    if out["status"] in ("outside the model", "not converged"):
        return out | {"text": tables["messages"][m]}
    b, beta, delta, rho, estimate, extent = tables["scalars"][a, i, j, k]
    R, psi = tables["R"][a, i, j, k], tables["psi"]
    x1, x2 = b * R * np.cos(psi), b * R * np.sin(psi) / beta
    out |= {"x1": np.concatenate([x1, -x1[::-1], -x1, x1[::-1]]), "x2": np.concatenate([x2, x2[::-1], -x2, -x2[::-1]]),
            "x": extent * tables["u"], "P1": tables["P1"][a, i, j, k], "P2": tables["P2"][a, i, j, k],
            "delta": delta, "perturbation": rho, "estimate": estimate}
    out["text"] = _first_order_text(out["status"], estimate)
    return out


def _first_order_text(status, estimate):
    """What the first-order view says besides the numbers (the same words as the browser's, js/first-order.js)."""
    words = (f"the first-order approach may be off by about {100 * estimate:.1f} % (the identity δ01, exact for the "
             f"full problem, is missed by that much)")
    if status == "doubtful":
        return f"doubtful: {words}, more than {100 * first_order.ACCURACY_WARN:g} %"
    return f"valid: {words}"


def first_order_counts(tables: dict) -> dict:
    """How many runs and views the first-order explorer holds, and how many views are outside the model or
    doubtful (formatted for the chapter's text)."""
    status = np.asarray(tables["status"])
    return {"runs": f"{status[..., 0].size:,}", "views": f"{status.size:,}",
            "outside": f"{int(np.sum(status >= 2)):,}", "doubtful": f"{int(np.sum(status == 1)):,}",
            "warn": f"{100 * first_order.ACCURACY_WARN:g}"}


def _save_views(name: str, arrays: dict, tables: dict, model: str, folder=None) -> None:
    """Store an explorer's views: ``arrays`` in ``<name>.npz``, the command, settings, messages and ``model`` (what was
    solved, in words) in ``<name>.json``."""
    store.write_npz(store.path(f"{name}.npz", folder), **arrays)
    meta = {"command": store.command(name), "settings": tables["settings"], "messages": tables["messages"],
            "model": model}
    store.write_json(store.path(f"{name}.json", folder), meta)


def _load_views(name: str, keys: tuple, folder=None) -> dict:
    """An explorer's stored views (:func:`_save_views`): the arrays (``keys`` must be there), messages and settings."""
    tables = store.read_npz(name, f"{name}.npz", folder, keys=keys)
    meta = store.read_json(name, f"{name}.json", folder, keys=("messages", "settings"))
    return tables | {"messages": meta["messages"], "settings": meta["settings"]}


def save_first_order(tables: dict, folder=None) -> None:
    """Store the first-order views: arrays in ``explorer-first-order.npz``, inputs and messages in ``.json``."""
    # single precision, as the browser gets them (the views are drawings; the tests allow for it)
    arrays = {k: (v.astype(np.float32) if v.dtype == np.float64 and v.size > 1000 else v)
              for k, v in tables.items() if isinstance(v, np.ndarray)}
    _save_views(_FIRST_ORDER_FILE, arrays, tables,
                "ContactModel(e1, e2, mu, chi, eps), StepLoad(F); cartilage.first_order.solve (marching)", folder)


def load_first_order(folder=None) -> dict:
    """The stored first-order views (see :func:`save_first_order`)."""
    return _load_views(_FIRST_ORDER_FILE, ("status",), folder)


# --------------------------------------------------------------------------- the physical explorer's values

def physical_values(**values) -> dict:
    """The physical explorer's numbers at slider values in its units (mm, MPa, 1e-15 m^4/(N s), N, s; the sliders not
    given at their defaults, :func:`cartilage.site.sliders.defaults`), from the
    closed form :func:`cartilage.symbolic.physical_zero_order` as the browser evaluates it; ``{"invalid": ...}``
    where a check of the closed form fails. ``findings`` lists the limits of the model (:data:`physical.LIMITS`)
    that the view exceeds, in the words the browser shows.

    The inputs are validated as the library validates them (a thickness, modulus or force <= 0, a negative
    permeability or time raise the library's errors), since the browser's sliders cannot reach such values.
    """
    settings = defaults("physical")
    unknown = sorted(set(values) - set(settings))
    if unknown:
        raise TypeError(f"physical_values takes the physical sliders {', '.join(settings)}; got {', '.join(unknown)}")
    si = _physical_si(settings | values)
    for n in (1, 2):
        physical.Layer(thickness=si[f"h{n}"], shear_modulus=si[f"mu{n}"], permeability=si[f"k{n}"])
    StepLoad(si["F"])
    inputs.times([0.0, si["t"]] if si["t"] > 0 else [si["t"]])
    out = symbolic.evaluate_steps(symbolic.physical_zero_order(), si)
    if "invalid" in out:
        return out
    return out | {"findings": _physical_findings(out, si["t"])}


#: the step of symbolic.physical_zero_order that gives each limit's value, and its time ("t" or 0)
PHYSICAL_LIMIT_STEPS = {"strain": ("strain_t", "t"), "zone_over_radius": ("zone_over_radius_t", "t"),
                        "thickness_over_zone": ("h_over_b", 0), "time_over_drainage": ("time_over_drainage_t", "t")}


def _physical_findings(values, t) -> list:
    """The messages of the limits that the closed-form values at time t (s) exceed, as
    :func:`cartilage.physical.validity` words them."""
    out = []
    for limit in physical.LIMITS:
        step, when = PHYSICAL_LIMIT_STEPS[limit.name]
        if values[step] > limit.limit:
            out.append(limit.message(values[step], t if when == "t" else 0.0))
    return out


def _physical_si(values):
    return {k: float(v) * PHYSICAL_UNITS[k] for k, v in values.items()}


DATASET = store.register(store.Dataset(
    _FIRST_ORDER_FILE, (f"{_FIRST_ORDER_FILE}.npz", f"{_FIRST_ORDER_FILE}.json"),
    lambda progress=None: first_order_tables(progress=progress), save_first_order, load_first_order,
    "the first-order explorer's stored views", "about a minute"))


# --------------------------------------------------------------------------- the physical explorer's first order

#: the physical explorer's first-order views: (e1, e2, eps_hat) on a grid that covers the joints of the presets in
#: every reading (e1 0.42 to 1, e2 0.42 to 1, |eps_hat| up to 0.82); the first order at t = 0 under a step load
PHYSICAL_FIRST_ORDER_GRID = {"e1": axis(0.2, 1.0, 0.1), "e2": axis(0.2, 2.0, 0.1), "eps_hat": axis(-1.0, 1.0, 0.05),
                             "angles": 13}
#: the scalars stored for every physical first-order view: the first order against the zero order of the same e1
#: (ratios of the approach, the peak pressure and the semi-axes along x1 and x2), and its estimated error
PHYSICAL_SCALARS = ("delta", "peak", "axis_1", "axis_2", "estimate")
_PHYSICAL_FIRST_ORDER_FILE = "explorer-physical-first-order"


def physical_first_order_tables(grid=PHYSICAL_FIRST_ORDER_GRID, progress=None) -> dict:
    """The first order at the instant of a step load, in the variables of :meth:`cartilage.physical.Joint.model`
    (mu = 1, F = 1, eps = eps_hat), for the physical explorer: arrays indexed ``[eps_hat, e1, e2, ...]``.

    At t = 0 the memory term is empty, so the dimensionless first order depends on e1, e2 and eps_hat alone, and its
    lengths scale with the zero order's as the joint's length scale (F/mu)^(1/6) does: the explorer multiplies the
    stored ratios by its own zero-order closed form. ``scalars``: :data:`PHYSICAL_SCALARS`; ``R``: the first-order
    contour over the zero-order semi-axis b0 along x1 at the first quadrant's angles ``psi`` (``x1 = b0 R cos psi``,
    ``x2 = b0 R sin psi / beta``, symmetric in both axes), with ``beta`` the first order's; ``status``
    (:data:`STATUS`) and ``message`` (an index into ``messages``, -1 for none).
    """
    psi = np.linspace(0.0, 0.5 * np.pi, grid["angles"])
    shape = (grid["eps_hat"].size, grid["e1"].size, grid["e2"].size)
    out = {"R": np.full(shape + (psi.size,), np.nan), "beta": np.full(shape, np.nan),
           "scalars": np.full(shape + (len(PHYSICAL_SCALARS),), np.nan), "status": np.zeros(shape, dtype=np.int8),
           "message": np.full(shape, -1, dtype=np.int16), "messages": []}
    load = StepLoad(1.0)
    for i, e1 in enumerate(grid["e1"]):
        zero = zero_order.solve(ContactModel(float(e1), 1.0, 1.0, 1.0), load, [0.0])
        b0, delta0, peak0 = zero.b[0], zero.delta[0], zero.peak[0]
        for a, eps in enumerate(grid["eps_hat"]):
            for j, e2 in enumerate(grid["e2"]):
                model = ContactModel(float(e1), float(e2), 1.0, 1.0, float(eps))
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore", AccuracyWarning)  # the view reports the estimate itself
                        sol = first_order.solve(model, load, [0.0])
                except (ValidityError, ConvergenceError) as error:
                    kind = "not converged" if isinstance(error, ConvergenceError) else "outside the model"
                    text = f"{kind}: {error}"
                    if text not in out["messages"]:
                        out["messages"].append(text)
                    out["message"][a, i, j] = out["messages"].index(text)
                    out["status"][a, i, j] = 3 if kind == "not converged" else 2
                    continue
                beta, B = sol.beta[0], sol.B[0]
                out["R"][a, i, j] = np.sqrt(B * zone.radius2(sol.beta, model.eps * sol.A, psi)[0]) / b0
                axes = sol.semi_axes()[0]
                out["beta"][a, i, j] = beta
                out["scalars"][a, i, j] = [sol.delta[0] / delta0, sol.peak[0] / peak0, axes[0] / b0,
                                           axes[1] / (b0 / zero.beta[0]), sol.error_estimate[0]]
                out["status"][a, i, j] = 1 if sol.error_estimate[0] > first_order.ACCURACY_WARN else 0
        if progress:
            progress(f"physical explorer's first order: e1 = {e1:g} done")
    return out | {"e1": grid["e1"], "e2": grid["e2"], "eps_hat": grid["eps_hat"], "psi": psi,
                  "settings": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in grid.items()}}


def physical_first_order_view(tables: dict, e1: float, e2: float, eps_hat: float) -> dict:
    """The physical explorer's first-order view, by the browser's lookup (js/physical.js): trilinear interpolation
    in (eps_hat, e1, e2) between the eight table points around the setting, where the first order holds at all
    eight. Returns ``status`` (:data:`STATUS`, or "outside the table"), ``text`` where there is no view (the
    message of the first failing table point), else the ratios of :data:`PHYSICAL_SCALARS`, ``beta`` and ``R``
    (the contour, as in :func:`physical_first_order_tables`)."""
    where = []
    for name, value in (("eps_hat", eps_hat), ("e1", e1), ("e2", e2)):
        grid = np.asarray(tables[name], dtype=float)
        if not grid[0] - 1e-9 <= value <= grid[-1] + 1e-9:
            return {"status": "outside the table",
                    "text": f"{name} = {value:.3g} is outside the explorer's first-order table ({grid[0]:g} to "
                            f"{grid[-1]:g}): cartilage.physical.solve(..., order=1) computes it"}
        f = (value - grid[0]) / (grid[1] - grid[0])
        k = min(max(int(np.floor(f)), 0), grid.size - 2)
        where.append((k, f - k))
    status = np.asarray(tables["status"])
    acc = 0.0
    for corner in np.ndindex(2, 2, 2):
        index = tuple(k + c for (k, _), c in zip(where, corner, strict=True))
        if status[index] >= 2:
            return {"status": STATUS[int(status[index])], "text": tables["messages"][int(tables["message"][index])]}
        weight = np.prod([w if c else 1.0 - w for (_, w), c in zip(where, corner, strict=True)])
        acc = acc + weight * np.concatenate([tables["scalars"][index], [tables["beta"][index]], tables["R"][index]])
    n = len(PHYSICAL_SCALARS)
    out = dict(zip(PHYSICAL_SCALARS, acc[:n], strict=True)) | {"beta": acc[n], "R": acc[n + 1:]}
    return out | {"status": "doubtful" if out["estimate"] > first_order.ACCURACY_WARN else "valid"}


def save_physical_first_order(tables: dict, folder=None) -> None:
    """Store the physical explorer's first-order views: arrays in ``.npz``, inputs and messages in ``.json``."""
    arrays = {k: v for k, v in tables.items() if isinstance(v, np.ndarray)}
    _save_views(_PHYSICAL_FIRST_ORDER_FILE, arrays, tables,
                "ContactModel(e1, e2, 1, 1, eps_hat), StepLoad(1), t = 0; cartilage.first_order.solve", folder)


def load_physical_first_order(folder=None) -> dict:
    """The stored physical first-order views (see :func:`save_physical_first_order`)."""
    return _load_views(_PHYSICAL_FIRST_ORDER_FILE, ("status", "scalars", "R"), folder)


PHYSICAL_DATASET = store.register(store.Dataset(
    _PHYSICAL_FIRST_ORDER_FILE, (f"{_PHYSICAL_FIRST_ORDER_FILE}.npz", f"{_PHYSICAL_FIRST_ORDER_FILE}.json"),
    lambda progress=None: physical_first_order_tables(progress=progress), save_physical_first_order,
    load_physical_first_order, "the physical explorer's first order at the instant of loading", "about 30 seconds"))
