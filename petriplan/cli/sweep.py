"""``petriplan sweep`` and ``petriplan sweep-plot``: run a planner over the cartesian product of
a sweep file's axes (each run in its own process, with time and memory limits), and plot the
results table."""

from __future__ import annotations

import argparse
import os

from petriplan.cli.common import positive_int


def add_parser(sub) -> None:
    p = sub.add_parser(
        "sweep",
        help="run many generated planning problems (a sweep file's cartesian product)",
        description="Run every point of a sweep file (generator parameters, mission templates, "
        "planner options, repetitions with seeds), each run in its own process with "
        "single-threaded solvers and a time and memory limit, and write one results table "
        "row per run (Parquet, or CSV with --csv).  Finished runs are kept in OUT.parts/ and "
        "skipped on restart; Ctrl-C keeps every finished run (exit 130).  "
        "Exit codes: 0 sweep done, 2 invalid input, 130 interrupted.",
    )
    p.add_argument("sweep", metavar="SWEEP.yaml", help="the sweep file")
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=positive_int,
        metavar="N",
        help=f"local worker processes (default: the cores, here {os.cpu_count() or 1})",
    )
    where.add_argument(
        "--scheduler",
        metavar="tcp://HOST:PORT",
        help="run on a Dask distributed cluster instead (needs petriplan[cluster])",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="RESULTS.parquet",
        help="the results table (.parquet, or .csv with --csv)",
    )
    p.add_argument("--csv", action="store_true", help="write CSV instead of Parquet")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress bar, no summary")
    p.set_defaults(func=run)

    q = sub.add_parser(
        "sweep-plot",
        help="standard plots of a sweep's results table (PNG)",
        description="Plot a results table of `petriplan sweep`: time against cells and robots, "
        "success rate by point, and cost ratios between planners when an axis varies the "
        "planner.  Exit codes: 0 done, 2 invalid input.",
    )
    q.add_argument("results", metavar="RESULTS.parquet", help="results table (.parquet or .csv)")
    q.add_argument("--out", required=True, metavar="DIR", help="directory for the PNG files")
    q.add_argument("--quiet", "-q", action="store_true", help="no summary")
    q.set_defaults(func=run_plot)


def run(args: argparse.Namespace) -> int:
    from petriplan.sweep.command import run_sweep_command

    return run_sweep_command(args)


def run_plot(args: argparse.Namespace) -> int:
    from petriplan.sweep.command import run_plot_command

    return run_plot_command(args)
