"""Where every page of the site is and which page shows a model element.

All pages sit in one folder, so a link is a file name (``requirement-REQ-SYS-001.html``)
with an optional anchor for a value or port shown on its owner's page; the one link out of the
folder is to a robustness study's page beside it (:data:`ROBUSTNESS`), when a study wrote the
set. File names are made of the id with anything but letters, digits, ``.``, ``_`` and ``-``
replaced.
"""

from __future__ import annotations

import re

from mrdamper.sysml.graph import SystemModel

INDEX = "index.html"
ELEMENTS = "elements.html"
DIAGRAMS = "diagrams.html"
COVERAGE = "coverage.html"
REPRODUCTION = "reproduction.html"
STUDY_PAGE = "robustness.html"  # a robustness study's page, at the top of its report folder
ROBUSTNESS = f"../{STUDY_PAGE}"  # the same, from the site's folder
EVIDENCE = "evidence"
FIGURES = "figures"

PAGE_PREFIX = {"requirement": "requirement", "block": "block", "usage": "case", "analysis": "case"}
FEATURE_KINDS = ("value", "port")


def safe(text: str) -> str:
    """``text`` usable as a file name and an HTML id."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", text)


def anchor(node_id: str) -> str:
    """The HTML id of a value or port row on its owner's page."""
    return "v-" + safe(node_id)


def diagram_page(view: str) -> str:
    """The page of one diagram view."""
    return f"diagram-{safe(view)}.html"


class Links:
    """The page of every element that has one; built once from the model."""

    def __init__(self, model: SystemModel) -> None:
        self._model = model
        self._pages: dict[str, str] = {}
        taken: set[str] = set()
        for node_id in sorted(model.graph):
            prefix = PAGE_PREFIX.get(model.kind(node_id))
            if prefix is None:
                continue
            name, n = f"{prefix}-{safe(node_id)}.html", 2
            while name.lower() in taken:  # ids differing only by a replaced character
                name, n = f"{prefix}-{safe(node_id)}-{n}.html", n + 1
            taken.add(name.lower())
            self._pages[node_id] = name

    def page(self, node_id: str) -> str | None:
        """The file of the page about ``node_id`` (requirement, block, constraint usage or analysis)."""
        return self._pages.get(node_id)

    def href(self, node_id: str) -> str | None:
        """A link to ``node_id``: its page, or its owner's page at its row for a value or port."""
        if node_id in self._pages:
            return self._pages[node_id]
        if node_id in self._model and self._model.kind(node_id) in FEATURE_KINDS:
            owner = self._model.owner(node_id)
            page = self._pages.get(owner) if owner else None
            return f"{page}#{anchor(node_id)}" if page else None
        return None

    def pages(self, kind: str) -> list[str]:
        """The ids of ``kind`` (``requirement``, ``block``, ``usage``, ``analysis``) that have a page, sorted."""
        return [n for n in sorted(self._pages) if self._model.kind(n) == kind]
