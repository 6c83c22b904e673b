"""``python -m petriplan``: the command line."""

from petriplan.cli import run

if __name__ == "__main__":  # not when a studio worker process (spawned) imports it
    run()
