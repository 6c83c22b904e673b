"""The sweep commands' bodies (placeholder while the package is written)."""

from __future__ import annotations

import argparse

from petriplan.errors import InputError


def run_sweep_command(args: argparse.Namespace) -> int:
    """Run ``petriplan sweep`` (not written yet)."""
    raise InputError("petriplan sweep is not ready yet", field="sweep")


def run_plot_command(args: argparse.Namespace) -> int:
    """Run ``petriplan sweep-plot`` (not written yet)."""
    raise InputError("petriplan sweep-plot is not ready yet", field="results")
