"""cartilage: the executable compendium of Koroleva, Rogosin & Mishuris (arXiv 1503.06206).

Every module, by floor, from the ground up. A module imports only from floors below its own, which
``make lint`` checks (import-linter, ``[tool.importlinter]`` in ``pyproject.toml``); ``CONTRIBUTING.md`` says where
a new study's code, data, figure, chapter and test go.

Ground (no knowledge of the problem's solution):

* :mod:`cartilage.relations` -- the formulas that map a joint in SI units onto the model, written once;
* :mod:`cartilage.inputs` -- validation of numbers, integers, arrays, times and memory;
* :mod:`cartilage.store` -- the one owner of ``book/data``: paths and the registry of stored data sets;
* :mod:`cartilage.solution` -- the protocol every solution offers (t, delta, area, peak, moment, semi_axes);
* :mod:`cartilage.errors` -- the one :class:`~cartilage.errors.ConvergenceError`;
* :mod:`cartilage.symbolic` -- sympy derivations by paper section (``formulation``, ``identities``, ``zero_order``,
  ``first_order``) and their typesetting (``typeset``).

The numerical core:

* :mod:`cartilage.model` -- the dimensionless model of ``EqFP_new`` (e1, e2, mu, chi, eps; ``Phi``, ``Psi2``);
* :mod:`cartilage.loads` -- non-decreasing load histories and K F;
* :mod:`cartilage.volterra` -- the operators K (``Operator``) and K^{-1} (``K_inv``);
* :mod:`cartilage.moments` -- the moments A_{k,l} over an ellipse (``IntPhi_kl``);
* :mod:`cartilage.zone` -- the first-order contact zone ``contact1`` and its validity;
* :mod:`cartilage.problem` -- a model, a load and a time grid, checked together;
* :mod:`cartilage.zero_order` -- the closed-form zero-order solution (Section 4.1);
* :mod:`cartilage.first_order` -- the first-order approximation and the algorithm of Section 5 (Section 4.2);
* :mod:`cartilage.reference` -- an independent numerical solution of the full unilateral problem;
* :mod:`cartilage.identities` -- the integral identities of Section 3, as checks on any solution.

Physics in SI units, and the named cases:

* :mod:`cartilage.physical` -- two cartilage layers on two bones, mapped onto the model, with the model's limits;
* :mod:`cartilage.cases` -- the book's canonical cases (models, loads, time grids), named once.

Studies (:mod:`cartilage.studies`), each computing what its chapter cites and owning its stored data set:

* :mod:`cartilage.studies.presets` -- eight joints from the literature, checked against their anatomy;
* :mod:`cartilage.studies.verification` -- the asymptotics against the reference solution;
* :mod:`cartilage.studies.first_order_range` -- where the first order holds, in eps;
* :mod:`cartilage.studies.thin_layer` -- the thin-layer model against three-dimensional elasticity;
* :mod:`cartilage.studies.finite_strain` -- the tangential term against a finite-strain finite-element peer
  (its ``solver`` needs NGSolve, ``requirements-fe.txt``);
* :mod:`cartilage.studies.biphasic` -- the time dependence against a linear biphasic finite-element peer (the creep
  chapter): its ``exact`` confined-compression series, its ``solver`` of one layer and ``two_layer`` solver of two
  (NGSolve), validated on confined compression; its ``creep`` cases: with the surfaces beside the zone sealed, as the
  thin-layer model assumes, two layers creep at the library's rate, not the printed one, and with free-draining
  surfaces faster.

The book's machinery (:mod:`cartilage.site`): :mod:`~cartilage.site.report` and :mod:`~cartilage.site.paper`
(numbers as printed, the paper's equation numbers), :mod:`~cartilage.site.sliders` (the explorers' one table),
:mod:`~cartilage.site.figures` (one function per figure), :mod:`~cartilage.site.explorers` (``tables``, ``static``
with its JavaScript in ``js/``, ``live``), :mod:`~cartilage.site.gallery` (every figure and
``python -m cartilage figures``).

Entry: :mod:`cartilage.__main__`, the one command line, ``python -m cartilage data|figures|gallery``.
"""

from .loads import RampLoad, StepLoad, TabulatedLoad
from .model import ContactModel

__all__ = ["ContactModel", "StepLoad", "RampLoad", "TabulatedLoad"]
__version__ = "0.1.0"
