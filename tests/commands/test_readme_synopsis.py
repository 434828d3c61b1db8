"""The README's command synopsis against the commands' own parsers: every option it shows exists."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import pytest

from mrdamper import cli
from mrdamper.commands import REGISTRY, entry

README = Path(__file__).resolve().parents[2] / "README.md"


def _synopsis() -> dict[str, set[str]]:
    """{command: the options its README lines show} from the code block under "## Commands"."""
    section = README.read_text().split("\n## Commands\n", 1)[1].split("\n## ", 1)[0]
    block = section.split("```bash\n", 1)[1].split("```", 1)[0]
    lines: list[str] = []
    for raw in block.splitlines():
        text = raw.split("#", 1)[0].rstrip()
        if raw[:1].isspace() and lines:
            lines[-1] += " " + text.strip()
        elif text:
            lines.append(text)
    shown: dict[str, set[str]] = {}
    for line in lines:
        words = line.split()
        assert words[0] == "mrdamper", line
        shown.setdefault(words[1], set()).update(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", line))
    return shown


def _options(name: str) -> set[str]:
    parser = cli.build_parser(REGISTRY, entry(name).load())
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    return {option for action in sub.choices[name]._actions for option in action.option_strings}  # noqa: SLF001


def test_the_readme_shows_every_registered_command() -> None:
    assert set(_synopsis()) == {registered.name for registered in REGISTRY}


@pytest.mark.parametrize("name", sorted(_synopsis()))
def test_every_option_the_readme_shows_is_one_the_command_takes(name: str) -> None:
    assert _synopsis()[name] - _options(name) == set()
