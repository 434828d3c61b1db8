"""The one exception family of mrdamper.

Every error a user can cause derives from :class:`MrdamperError` and also from the
matching built-in, so callers may catch either. Each carries the place it refers to
(file and line, or element id) and renders its own one-line message.
"""

from __future__ import annotations

from pathlib import Path


class MrdamperError(Exception):
    """Base of every error mrdamper raises on purpose.

    ``file``/``line`` point into an input document, ``element`` names a model element
    or parameter. The message rendered by ``str()`` starts with the most precise place.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | Path | None = None,
        line: int | None = None,
        element: str | None = None,
    ) -> None:
        self.message = message
        self.file = str(file) if file is not None else None
        self.line = line
        self.element = element
        super().__init__(self.render())

    def render(self) -> str:
        """The message prefixed by its place: ``file:line: element: message`` (parts that are known)."""
        place = ""
        if self.file is not None:
            place = self.file if self.line is None else f"{self.file}:{self.line}"
            place += ": "
        if self.element is not None:
            place += f"{self.element}: "
        return place + self.message


class LoadError(MrdamperError, ValueError):
    """An input document is malformed or does not validate."""


class UnitError(MrdamperError, ValueError):
    """A unit is unknown or incompatible with the one expected."""


class ModelError(MrdamperError, ValueError):
    """The model graph is inconsistent (dangling reference, duplicate id, ...)."""


class ParameterError(MrdamperError, ValueError):
    """A physical parameter is impossible (negative mass, zero gap, unknown name, NaN)."""


class OutputError(MrdamperError, ValueError):
    """An output path cannot take the reports (a file, the working folder, a folder of other files)."""


class UsageError(MrdamperError, ValueError):
    """Command-line options that do not go together."""


class SolverError(MrdamperError, RuntimeError):
    """A numerical solver failed or produced a non-finite result."""


class ProblemsError(LoadError):
    """Several problems found in one pass over a project, root causes first.

    ``problems`` holds each one with its own place; ``str()`` renders one per line.
    """

    def __init__(self, problems: list[MrdamperError]) -> None:
        self.problems = list(problems)
        super().__init__(f"{len(self.problems)} problems")

    def render(self) -> str:
        """Every problem's own rendering, one per line."""
        return "\n".join(p.render() for p in self.problems)


def raise_all(problems: list[MrdamperError]) -> None:
    """Raise nothing for no problem, the problem itself for one, :class:`ProblemsError` for more."""
    if len(problems) == 1:
        raise problems[0]
    if problems:
        raise ProblemsError(problems)
