"""The book's own Sphinx extensions (``book/_ext``): equation tags, exercises for a class, the cite-this footer.

The built pages are checked in the browser tests; here the rules themselves, against the sources they read.
"""

from __future__ import annotations

import json
import os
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
    assert "run-yourself" in text and "cartilage-source.zip" in text  # the note links the students' archive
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
    students = citation.footer(cff, archive=True, students=True)
    assert "students' edition" in students and "{archive}" in students and "make lab" in students


def _answers(notebook: dict) -> int:
    """How many answers a notebook holds: Solution and Answer dropdowns, and solution cells."""
    text = "".join("".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "markdown")
    return (len(re.findall(r"^:::\{admonition\} (?:Solution|Answer)\b", text, re.M))
            + sum(exercises.TAG in c.get("metadata", {}).get("tags", []) for c in notebook["cells"]))


def test_the_students_archive_holds_every_chapter_and_no_answer(tmp_path):
    """The students' build's source archive (citation.archive with students=True): every chapter of the commit, with
    its exercises and its note on how to run it, none of its answers, no tests (they check the answers); the library
    and the data whole. The teachers' archive of the same commit holds the answers (the check is not vacuous)."""
    import subprocess
    import zipfile

    if subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True).returncode:
        pytest.skip("not a git checkout: the build writes no archive")
    teachers, students = tmp_path / "t", tmp_path / "s"
    assert citation.archive(teachers) and citation.archive(students, students=True)
    mask = os.umask(0o022)
    os.umask(mask)
    assert (students / citation.ARCHIVE).stat().st_mode & 0o777 == 0o666 & ~mask  # as any file the build writes
    with zipfile.ZipFile(teachers / citation.ARCHIVE) as t, zipfile.ZipFile(students / citation.ARCHIVE) as s:
        names, kept = set(t.namelist()), set(s.namelist())
        chapters = sorted(n for n in names if n.startswith("cartilage/book/") and n.endswith(".ipynb"))
        assert chapters and set(chapters) <= kept
        assert sum(_answers(json.loads(t.read(n))) for n in chapters) > 0
        for name in chapters:
            full, stripped = json.loads(t.read(name)), json.loads(s.read(name))
            assert _answers(stripped) == 0, name
            first = "".join(stripped["cells"][0]["source"])
            assert "run-yourself" in first and "cartilage-source.zip" in first, name
            exercises_of = lambda nb: json.dumps(nb).count(":::{admonition} Exercise")  # noqa: E731
            assert exercises_of(stripped) == exercises_of(full), name
        assert not any(n.startswith("cartilage/tests/") for n in kept)
        assert any(n.startswith("cartilage/tests/") for n in names)
        for name in names - kept:
            assert name.startswith("cartilage/tests/"), name
        for name in kept - set(chapters):  # the library, the data, the Makefile: byte for byte
            assert s.read(name) == t.read(name), name
