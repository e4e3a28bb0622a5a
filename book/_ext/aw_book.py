"""Additions for the workbook's book.

* ``:::{solution}`` (book/build.py wraps the markdown cells tagged ``solution`` in it) renders as
  MyST-NB's hidden code cells do: closed until the reader opens it.
* Display equations that break lines keep their ``\\tag``: Sphinx wraps a display with ``\\\\`` in
  ``split``, where MathJax refuses ``\\tag``; an equation with its own environment is passed on as
  written, and a bare multi-line one gets ``split`` with its tag outside.
* MathJax is loaded on every page, so the search page (_static/aw-search.js) typesets the TeX
  that its results quote.
"""

import re

from docutils import nodes
from docutils.parsers.rst import Directive
from sphinx.transforms import SphinxTransform

TAG = re.compile(r"\\tag\*?\{[^}]*\}")


class solution(nodes.Element):
    """A solution: closed until the reader opens it."""


class SolutionDirective(Directive):
    """The content, parsed as MyST, inside a fold."""

    has_content = True

    def run(self):
        node = solution()
        self.state.nested_parse(self.content, self.content_offset, node)
        return [node]


def visit_solution(self, node):
    # The markup of MyST-NB's hidden code cells (its style sheet keys on it), so both kinds of solution
    # look and work alike.
    self.body.append('<div class="cell docutils container aw-solution-cell">\n'
                     '<details class="admonition hide above-input aw-solution">\n'
                     '<summary aria-label="Toggle the solution">\n'
                     '<p class="collapsed admonition-title">Show the solution</p>\n'
                     '<p class="expanded admonition-title">Hide the solution</p>\n</summary>\n')


def depart_solution(self, node):
    self.body.append("</details>\n</div>\n")


def tagged_display(tex: str) -> str | None:
    """The TeX to hand to MathJax unchanged for a display Sphinx would wrap badly, else None."""
    if "\\\\" not in tex or ("\\tag" not in tex and "\\begin{" not in tex):
        return None                           # Sphinx's own wrapping is right
    if "\\begin{" not in tex:
        tex = "\\begin{split}" + TAG.sub("", tex) + "\\end{split}" + "".join(TAG.findall(tex))
    return "\\[" + tex + "\\]"


class KeepEquationTags(SphinxTransform):
    default_priority = 500

    def apply(self):
        for node in self.document.findall(nodes.math_block):
            if node.get("nowrap") or node.get("no-wrap"):
                continue
            tex = tagged_display(node.astext())
            if tex is not None:
                node["nowrap"] = True
                node.children = [nodes.Text(tex)]


def setup(app):
    app.add_node(solution, html=(visit_solution, depart_solution))
    app.add_directive("solution", SolutionDirective)
    app.add_transform(KeepEquationTags)
    app.set_html_assets_policy("always")     # MathJax on every page: search results quote TeX too
    return {"parallel_read_safe": True, "parallel_write_safe": True}
