"""The book's parameter explorers: three views a reader moves with sliders, in the HTML book without a kernel and
in Jupyter with one.

A reader of the HTML book (or a student with no Python) moves sliders in the browser; nothing is computed there
except looking up, scaling and drawing what the library computed beforehand:

* :mod:`.tables` -- the numbers of every view (zero order from e1-scaled tables, first order from stored runs,
  physical units from the sympy closed form, with the first order at the instant of loading from stored runs in
  the reading the reader picks), and the stored data sets "explorer-first-order" and
  "explorer-physical-first-order";
* :mod:`.static` -- the Bokeh explorers of the HTML book, whose JavaScript is in ``js/``;
* :mod:`.live` -- the ipywidgets explorers for Jupyter (``make lab``), computed on the fly.

The sliders themselves (ranges, steps, defaults, units) are one table, :mod:`cartilage.site.sliders`.
"""

from ..sliders import FIRST_ORDER_GRID, LIVE_STEPS, LOAD_NAMES, PHYSICAL_UNITS, SLIDERS, ZERO_ORDER_GRID
from .live import explain, live
from .static import StaticExplorer, first_order_static, physical_code, physical_static, zero_order_static
from .tables import (
    DATASET,
    PHYSICAL_DATASET,
    PHYSICAL_FIRST_ORDER_GRID,
    PHYSICAL_LIMIT_STEPS,
    PHYSICAL_SCALARS,
    STATUS,
    first_order_counts,
    first_order_tables,
    first_order_view,
    load_first_order,
    load_physical_first_order,
    physical_first_order_tables,
    physical_first_order_view,
    physical_values,
    save_first_order,
    zero_order_tables,
    zero_order_view,
)

__all__ = ["FIRST_ORDER_GRID", "LIVE_STEPS", "LOAD_NAMES", "PHYSICAL_UNITS", "SLIDERS", "ZERO_ORDER_GRID", "explain",
           "live", "StaticExplorer", "first_order_static", "physical_code", "physical_static", "zero_order_static",
           "DATASET", "PHYSICAL_LIMIT_STEPS", "STATUS", "first_order_counts", "first_order_tables", "first_order_view",
           "load_first_order", "physical_values", "save_first_order", "zero_order_tables", "zero_order_view",
           "PHYSICAL_DATASET", "PHYSICAL_FIRST_ORDER_GRID", "PHYSICAL_SCALARS", "load_physical_first_order",
           "physical_first_order_tables", "physical_first_order_view"]
