"""Allow ``python -m mrdamper``."""

from mrdamper.cli import run

run()
