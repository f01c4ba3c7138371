"""The book's Sphinx extension for citations of the paper: after every label of the paper that the text cites as
inline code (```EqFP_new```), the number the printed paper shows, "EqFP_new (2.14)".

The numbers come from the paper's LaTeX source through :func:`cartilage.site.paper.equation_numbers` (tested in
``tests/test_paper.py``), so none is typed by hand. Code blocks and code cells hold no inline literals, so they
are left alone; a number already written after a label is not repeated.

One numbering in the text, the paper's: a displayed equation of the book labelled after an equation of the paper
(``eq-EqFP_new``) shows, and is referenced by, the paper's number (2.14); the book's own equations show and are
referenced by a name (:data:`NAMES`), never by a count of the book's own. :func:`equation_tag` is the rule (tested in
``tests/test_paper_numbers.py``).
"""

from __future__ import annotations

from docutils import nodes


def _number(app, doctree, docname) -> None:
    from cartilage.site import paper

    numbers = paper.equation_numbers()
    for node in list(doctree.findall(nodes.literal)):
        label = node.astext()
        if label not in numbers:
            continue
        text = f"\u00a0({numbers[label]})"
        parent = node.parent
        index = parent.index(node)
        following = parent[index + 1] if index + 1 < len(parent) else None
        if isinstance(following, nodes.Text) and following.astext().lstrip().startswith(f"({numbers[label]})"):
            continue
        parent.insert(index + 1, nodes.inline(text, text, classes=["paper-number"]))


#: the names of the book's own displayed equations (label without "eq-"), for the ones no equation of the paper has
NAMES = {
    "EqFP_new-f": "2.14",  # the paper's dimensionless form, written out in the formulation chapter
    "EqForPhi-derived": "gap, derived",
    "EqForPress-derived": "governing equation, derived",
    "EqForPress_inf1-corrected": "one layer, corrected",
    "EqForW-physical": "one layer, SI units",
    "EqForW_n-physical": "two layers, SI units",
    "M-bound": "moment bound",
    "b0-from-load": "size from the load",
    "biphasic": "biphasic mixture",
    "closure": "closure",
    "creep-law": "creep law",
    "creep-one-layer": "one layer, SI units",
    "consistent-gap": "consistent gap",
    "gap": "gap",
    "lcp": "complementarity",
    "scaled": "scaled problem",
    "traction-complete": "complete first order",
}


def _plain(label: str) -> str:
    return label.replace("{", "").replace("}", "")


def equation_tag(label: str, numbers: dict) -> str:
    """What the book shows for its displayed equation ``eq-<label>``: the paper's number if the label is one of the
    paper's (braces aside, ``A_kl_int_fin`` is ``A_{kl}_int_fin``), else its name from :data:`NAMES`."""
    plain = {_plain(k): v for k, v in numbers.items()}
    if label in NAMES:
        return NAMES[label]
    if _plain(label) in plain:
        return plain[_plain(label)]
    raise KeyError(f"the book's equation eq-{label} is neither an equation of the paper nor named in NAMES "
                   "(book/_ext/paper_numbers.py)")


def tags_by_id(numbers: dict) -> dict:
    """:func:`equation_tag` by the id docutils gives an equation labelled ``eq-<label>`` (lower case, hyphens:
    ``eq-EqFP_new2`` is ``equation-eq-eqfp-new2``), for every label of the paper and every name of :data:`NAMES`."""
    labels = {_plain(label) for label in numbers} | set(NAMES)
    return {f"equation-{nodes.make_id('eq-' + label)}": equation_tag(label, numbers) for label in labels}


def _tags(app, env) -> None:
    # after Sphinx has numbered the equations (env-get-updated) and before any page or reference is written
    from sphinx.errors import ExtensionError

    from cartilage.site import paper

    tags = tags_by_id(paper.equation_numbers())
    for docname, figures in env.toc_fignumbers.items():
        equations = figures.get("displaymath", {})
        for node_id in equations:
            if node_id not in tags:
                raise ExtensionError(f"{docname}: the equation {node_id} is neither an equation of the paper nor named "
                                     "in NAMES (book/_ext/paper_numbers.py)")
            equations[node_id] = (tags[node_id],)


def setup(app):
    app.connect("doctree-resolved", _number)
    app.connect("env-check-consistency", _tags)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
