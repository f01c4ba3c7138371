"""The studies built on the solvers: each computes what its chapter cites and registers its stored data with
:mod:`cartilage.store`.

* :mod:`.presets` -- eight joints from the literature in SI units, checked against their anatomy (joints chapter);
* :mod:`.verification` -- the asymptotics against the reference solution (verification chapter);
* :mod:`.first_order_range` -- where the first order holds, in eps (first-order chapter);
* :mod:`.thin_layer` -- the thin-layer model against three-dimensional elasticity, ContactMechanics the peer
  (thin-layer chapter).

The peers are optional: :func:`missing` says what to install for one, and :func:`require` raises that, in one line,
where a module cannot work without it.
"""

import importlib.util

#: the optional peers: module -> (what it is, the requirements file that installs it)
PEERS = {"ngsolve": ("NGSolve", "requirements-fe.txt"), "ContactMechanics": ("ContactMechanics",
                                                                            "requirements-peers.txt")}


def missing(module: str) -> str:
    """"" when the optional peer ``module`` can be imported, otherwise what to install."""
    what, requirements = PEERS[module]
    if importlib.util.find_spec(module) is not None:
        return ""
    return f"{what} is not installed: pip install -r {requirements}"


def require(module: str, needed_by: str) -> None:
    """ModuleNotFoundError in one line, naming what to install, unless the optional peer ``module`` is installed."""
    reason = missing(module)
    if reason:
        raise ModuleNotFoundError(f"{needed_by} needs an optional peer; {reason}", name=module)
