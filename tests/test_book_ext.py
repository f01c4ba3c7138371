"""The book's own Sphinx extensions (``book/_ext``): equation tags, exercises for a class, the cite-this footer.

The built pages are checked in the browser tests; here the rules themselves, against the sources they read.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "book" / "_ext"))

import citation  # noqa: E402
import exercises  # noqa: E402
import paper_numbers  # noqa: E402

from cartilage.site import paper  # noqa: E402

CHAPTERS = sorted((ROOT / "book").glob("*.ipynb"))


def _sources():
    for path in [*CHAPTERS, *sorted((ROOT / "book").glob("*.md"))]:
        if path.suffix == ".md":
            yield path, path.read_text(encoding="utf-8")
        else:
            cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
            yield path, "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")


def test_every_displayed_equation_has_the_papers_number_or_a_name():
    numbers = paper.equation_numbers()
    labels = {m for _, text in _sources() for m in re.findall(r"\$\$ \(eq-([A-Za-z0-9_-]+)\)", text)}
    assert len(labels) > 30
    tags = {label: paper_numbers.equation_tag(label, numbers) for label in labels}
    # the paper's own: its printed numbers, read from the LaTeX source
    assert tags["EqFP_new"] == "2.14" and tags["zero"] == "4.1" and tags["A_kl_int_fin"] == numbers["A_{kl}_int_fin"]
    # the book's own: a name, never a number of the book's
    assert tags["closure"] == "closure" and not re.fullmatch(r"\d+", tags["gap"])
    with pytest.raises(KeyError, match="neither an equation of the paper nor named"):
        paper_numbers.equation_tag("no-such-equation", numbers)
    # by the ids Sphinx gives the equations (lower case, hyphens), as the build looks them up
    by_id = paper_numbers.tags_by_id(numbers)
    assert by_id["equation-eq-eqfp-new2"] == numbers["EqFP_new2"]
    assert by_id["equation-eq-a-kl-int-fin"] == tags["A_kl_int_fin"]
    assert all(by_id[f"equation-{paper_numbers.nodes.make_id('eq-' + label)}"] == tag for label, tag in tags.items())


def test_no_test_names_in_the_chapters_prose():
    """The chapters say what is checked, in words; the errata (the record of each discrepancy with its test), the
    gallery and the equation index are reference pages and name their tests."""
    reference = {"errata.md", "gallery.md", "equations.ipynb"}
    found = [(p.name, m) for p, text in _sources() if p.name not in reference
             for m in re.findall(r"tests/\w+\.py::\w+|`test_\w+`", text)]
    assert found == []


def test_solution_cells_follow_a_solution_and_exercises_say_kind_and_duration():
    kinds = {"pen and paper": "pen-and-paper", "coding": "coding"}
    count = 0
    for path in CHAPTERS:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for n, cell in enumerate(cells):
            text = "".join(cell["source"])
            if cell["cell_type"] == "code" and exercises.TAG in cell["metadata"].get("tags", []):
                before = "".join(cells[n - 1]["source"])
                assert re.findall(r"^:::\{admonition\} (\w+)", before, re.M)[-1] == "Solution", (path.name, n)
            for match in re.finditer(r"^:::\{admonition\} Exercise \d+ \(([^,]+), (\d+) min\):.*\n:class: (.*)$",
                                     text, re.M):
                count += 1
                assert match.group(3) == f"exercise {kinds[match.group(1)]}", (path.name, match.group(0))
            assert len(re.findall(r"^:::\{admonition\} Exercise", text, re.M)) == len(
                re.findall(r"^:::\{admonition\} Exercise \d+ \((?:pen and paper|coding), \d+ min\):", text, re.M))
    assert count >= 25


def test_students_notebooks_keep_no_answer():
    path = ROOT / "book" / "first-order.ipynb"
    notebook = json.loads(path.read_text(encoding="utf-8"))
    stripped = exercises.strip_notebook(notebook)
    text = json.dumps(stripped)
    assert ":::{admonition} Solution" not in text and ":::{admonition} Answer" not in text
    assert "run-yourself" not in text and "cartilage-source.zip" not in text
    assert not any(exercises.TAG in c["metadata"].get("tags", []) for c in stripped["cells"])
    # everything else is kept: every exercise, every other cell
    assert text.count(":::{admonition} Exercise") == json.dumps(notebook).count(":::{admonition} Exercise") == 4
    solutions = sum(exercises.TAG in c["metadata"].get("tags", []) for c in notebook["cells"])
    assert len(stripped["cells"]) == len(notebook["cells"]) - solutions


def test_every_chapter_starts_by_saying_how_to_run_it():
    for path in CHAPTERS:
        first = "".join(json.loads(path.read_text(encoding="utf-8"))["cells"][0]["source"])
        assert "run-yourself" in first and "`make lab`" in first and "cartilage-source.zip" in first, path.name


def test_cite_block_is_the_citation_file():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    own, cited = citation.citations(cff)
    assert own.startswith("The cartilage compendium team (2026). Biphasic cartilage contact") and "0.1.0" in own
    assert cited.startswith("Koroleva, A. A.; Rogosin, S. V.; Mishuris, G. S. (2015). Analysis of the unilateral")
    assert cited.endswith("arXiv:1503.06206.")
    html = citation.footer(cff, archive=True)
    assert 'href="https://arxiv.org/abs/1503.06206"' in html and "{archive}" in html and "make lab" in html
    assert "{archive}" not in citation.footer(cff, archive=False)
    assert "students' edition" in citation.footer(cff, archive=False, students=True)
