"""``petriplan sweep`` and ``petriplan sweep-plot``: run a planner over the cartesian product of
a sweep file's axes (each run in its own process, with time and memory limits), and plot the
results table."""

from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Any

from petriplan.cli.common import Printer, check_output_path, positive_int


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


class _Bar:
    """A progress bar with ETA on stderr: tqdm when it is installed, else a line of text every
    few seconds."""

    def __init__(self, total: int, done: int, enabled: bool):
        self.total, self.done, self.enabled = total, done, enabled
        self.started = time.monotonic()
        self.ran = 0
        self.next_at = self.started + 2.0
        self.tqdm: Any = None
        if not enabled:
            return
        try:
            from tqdm import tqdm
        except ImportError:
            return
        self.tqdm = tqdm(total=total, initial=done, unit="run", file=sys.stderr, dynamic_ncols=True)

    def update(self, row: dict[str, Any]) -> None:
        self.done += 1
        self.ran += 1
        if not self.enabled:
            return
        if self.tqdm is not None:
            self.tqdm.set_postfix_str(str(row.get("status")), refresh=False)
            self.tqdm.update(1)
            return
        now = time.monotonic()
        if now < self.next_at and self.done < self.total:
            return
        self.next_at = now + 2.0
        elapsed = now - self.started
        eta = elapsed / self.ran * (self.total - self.done)
        print(
            f"petriplan: sweep {self.done} of {self.total} runs, {elapsed:.0f} s elapsed, "
            f"ETA {eta:.0f} s",
            file=sys.stderr,
            flush=True,
        )

    def close(self) -> None:
        if self.tqdm is not None:
            self.tqdm.close()


def run(args: argparse.Namespace) -> int:
    """``petriplan sweep``: run the sweep file's runs not done yet, write the table."""
    from petriplan.sweep.config import load_sweep
    from petriplan.sweep.driver import run_sweep

    suffix = (".csv",) if args.csv else (".parquet",)
    check_output_path(args.out, "--out", suffix)
    say = Printer(quiet=args.quiet)
    sweep = load_sweep(args.sweep)
    where = args.scheduler or f"{args.workers or os.cpu_count() or 1} local workers"
    bar: _Bar | None = None

    def start(total: int, done: int) -> None:
        nonlocal bar
        say(
            f"sweep     {sweep.name}: {sweep.n_points} points x {sweep.repeat} repeats = "
            f"{total} runs ({', '.join(sweep.axes) or 'no axis'})",
            f"runs      {done} finished before, {total - done} to run on {where}",
        )
        sys.stdout.flush()
        bar = _Bar(total, done, enabled=not args.quiet)

    try:
        outcome = run_sweep(
            sweep,
            args.out,
            workers=args.workers,
            scheduler=args.scheduler,
            as_csv=args.csv,
            on_start=start,
            on_row=lambda row: bar.update(row) if bar is not None else None,
        )
    finally:
        if bar is not None:
            bar.close()
    counts = ", ".join(f"{n} {s}" for s, n in sorted(outcome.statuses.items()))
    say(f"status    {counts or 'no run'}", f"wrote     {args.out}")
    return 0


def run_plot(args: argparse.Namespace) -> int:
    """``petriplan sweep-plot``: the standard plots of a results table."""
    from petriplan.sweep.plots import plot_results
    from petriplan.sweep.results import read_table

    rows = read_table(args.results)
    written = plot_results(rows, args.out)
    say = Printer(quiet=args.quiet)
    say(*(f"wrote     {p}" for p in written))
    return 0
