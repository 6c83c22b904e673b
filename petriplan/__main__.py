"""``python -m petriplan``: the command line."""

from petriplan.cli import run

run()
