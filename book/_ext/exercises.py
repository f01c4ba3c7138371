"""The book's exercises for a class: answers only inside their dropdowns, and a build without them for students.

In a chapter an exercise is an admonition titled "Exercise n (kind, duration): ..." and its answer a dropdown
admonition titled "Solution" (the answers of "Check your understanding" are titled "Answer"). A coding exercise's
answer may go on in code cells tagged ``solution``, right after the markdown cell that ends with its Solution.

* Default build: each ``solution`` cell, input and output, is moved into the Solution dropdown before it, so that
  nothing of an answer is in plain view.
* Student build (``hide_solutions: true`` in the Sphinx config; ``make book-student``): every Solution and Answer
  dropdown and every ``solution`` cell is removed from the pages, and from the notebooks the pages offer for
  download (``_sources/``), which are rewritten without them once the build is done; each chapter's note that
  links the source stays, and links the students' archive, the source without the answers and the tests
  (``book/_ext/citation.py``).

The rules are in :func:`is_answer` and :func:`strip_notebook`, tested in ``tests/test_exercises.py``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from docutils import nodes

#: the titles of the admonitions that hold an answer
ANSWER_TITLES = ("Solution", "Answer")
#: the tag of a code cell that belongs to the Solution before it
TAG = "solution"
# a MyST answer admonition in a markdown cell, from its fence to the closing fence
_ANSWER_BLOCK = re.compile(r"^:::\{admonition\} (?:" + "|".join(ANSWER_TITLES) + r")\b.*?^:::[ \t]*\n?",
                           re.M | re.S)
#: the class of each chapter's "Run this chapter yourself" note, which links the source archive (in the students'
#: build, theirs, without the answers)
RUN_YOURSELF = "run-yourself"


def is_answer(node) -> bool:
    """Whether a doctree node is an answer admonition (its title is one of :data:`ANSWER_TITLES`)."""
    if not isinstance(node, nodes.admonition) or not node.children:
        return False
    title = node.children[0]
    return isinstance(title, nodes.title) and title.astext().strip() in ANSWER_TITLES


def _is_solution_cell(node) -> bool:
    return (isinstance(node, nodes.container) and node.get("nb_element") == "cell_code"
            and TAG in node.get("cell_metadata", {}).get("tags", []))


def _previous_answer(cell):
    """The Solution admonition that the solution cell ``cell`` continues: the last answer before it among its
    siblings, with only other solution cells between."""
    parent = cell.parent
    for sibling in reversed(parent.children[:parent.index(cell)]):
        if is_answer(sibling):
            return sibling
        if not _is_solution_cell(sibling) and not isinstance(sibling, nodes.target):
            return None
    return None


def _doctree_read(app, doctree) -> None:
    hide = app.config.hide_solutions
    for cell in list(doctree.findall(_is_solution_cell)):
        answer = _previous_answer(cell)
        if answer is None:
            raise ValueError(f"{app.env.docname}: a code cell tagged {TAG!r} does not follow a Solution dropdown")
        cell.parent.remove(cell)
        if not hide:
            answer.append(cell)
    if hide:
        for answer in list(doctree.findall(is_answer)):
            answer.parent.remove(answer)


def strip_notebook(notebook: dict) -> dict:
    """A notebook without its answers: no ``solution`` cells and no Solution or Answer admonitions in markdown."""
    cells = []
    for cell in notebook["cells"]:
        if TAG in cell.get("metadata", {}).get("tags", []):
            continue
        if cell["cell_type"] == "markdown":
            text = _ANSWER_BLOCK.sub("", "".join(cell["source"]))
            cell = cell | {"source": text.splitlines(keepends=True)}
        cells.append(cell)
    return notebook | {"cells": cells}


def _build_finished(app, exception) -> None:
    if exception is not None or not app.config.hide_solutions or app.builder.format != "html":
        return
    for path in (Path(app.outdir) / "_sources").rglob("*.ipynb"):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        path.write_text(json.dumps(strip_notebook(notebook), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def setup(app):
    app.add_config_value("hide_solutions", False, "env")
    app.connect("doctree-read", _doctree_read)
    app.connect("build-finished", _build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
