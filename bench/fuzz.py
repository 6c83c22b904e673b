"""The command-line fuzzer's long run: the properties of ``tests/test_fuzz.py`` on thousands of
Hypothesis cases (``tests/fuzz_strategies.py``: random and mutated scenario documents, missions
and options for ``plan``, ``route`` and ``verify``).

Every case must end with exit 0, 2, 3 or 4, print no traceback and no "internal error", leave
no temporary file and no JSON that does not parse, and end within the time bound.  Cases run
in-process in a child process (``petriplan.cli.main``, under the per-case ``setitimer``
watchdog); the parent waits for each a little longer than the bound, and replaces the child
when it does not answer (a hang the watchdog could not stop: a long call in C).

    python bench/fuzz.py                          # 4,000 cases or 20 minutes
    python bench/fuzz.py --cases 300 --no-write   # quick look
    python bench/fuzz.py --budget-s 60 --seed 7

Prints counts by command and exit code, by what was hostile and exit code, the slowest cases
and every failure (also written as JSON to ``--failures``, to replay), and writes the ``fuzz``
section of bench/RESULTS.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import multiprocessing as mp
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from _results import machine, table, update_section  # noqa: E402  (puts the repo on the path)

from tests.fuzz_strategies import Case, cases, run_case

#: cases one child runs before it is replaced (bounds what a long run accumulates)
CASES_PER_CHILD = 400
#: how much longer than the bound the parent waits before it replaces the child
GRACE_S = 15.0


def _child(conn, bound_s: float) -> None:
    """Run the cases the parent sends; answer each with its outcome (a plain dict)."""
    import warnings

    warnings.simplefilter("ignore", DeprecationWarning)  # Spot's SWIG types on import
    while True:
        case = conn.recv()
        if case is None:
            return
        with tempfile.TemporaryDirectory(prefix="petriplan-fuzz-") as folder:
            o = run_case(case, Path(folder), bound_s)
        conn.send(
            {
                "code": o.code,
                "seconds": o.seconds,
                "problems": o.problems,
                "stderr": o.stderr[-1500:],
                "warnings": o.warnings[:3],
            }
        )


class Runner:
    """One child process at a time; a new one after :data:`CASES_PER_CHILD` cases or a hang."""

    def __init__(self, bound_s: float):
        self.bound_s = bound_s
        self.ctx = mp.get_context("spawn")
        self.proc = None
        self.conn = None
        self.used = 0

    def _start(self) -> None:
        self.conn, child = self.ctx.Pipe()
        self.proc = self.ctx.Process(target=_child, args=(child, self.bound_s), daemon=True)
        self.proc.start()
        self.used = 0

    def stop(self, kill: bool = False) -> None:
        if self.proc is None:
            return
        if not kill:
            try:
                self.conn.send(None)
                self.proc.join(5)
            except (OSError, BrokenPipeError):
                pass
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(5)
        self.proc = None

    def run(self, case: Case) -> dict:
        if self.proc is None or self.used >= CASES_PER_CHILD:
            self.stop()
            self._start()
        self.used += 1
        t0 = time.perf_counter()
        self.conn.send(case)
        wait = 2 * self.bound_s + GRACE_S  # verify: a plan step and the command, each bounded
        if self.conn.poll(wait):
            try:
                return self.conn.recv()
            except EOFError:
                pass
        died = not self.proc.is_alive()
        self.stop(kill=True)
        what = "the child died" if died else f"no answer after {wait:g} s (a hard hang)"
        return {
            "code": None,
            "seconds": time.perf_counter() - t0,
            "problems": [what],
            "stderr": "",
            "warnings": [],
        }


class _Budget(KeyboardInterrupt):
    """The time budget is spent: stops Hypothesis at once (it re-raises KeyboardInterrupt)."""


def fuzz(n_cases: int, budget_s: float, seed: int, bound_s: float) -> tuple[list[dict], float]:
    from hypothesis import HealthCheck, Phase, given, settings
    from hypothesis import seed as hseed

    runner = Runner(bound_s)
    records: list[dict] = []
    t0 = time.perf_counter()

    @hseed(seed)
    @settings(
        max_examples=n_cases,
        deadline=None,
        database=None,
        phases=[Phase.generate],  # no shrinking: failures are recorded, not raised
        suppress_health_check=list(HealthCheck),
    )
    @given(case=cases())
    def one(case: Case) -> None:
        if time.perf_counter() - t0 > budget_s:
            raise _Budget()
        out = runner.run(case)
        records.append({"case": case, **out})
        if len(records) % 100 == 0:
            bad = sum(1 for r in records if r["problems"])
            print(
                f"  {len(records)} cases, {bad} failing, {time.perf_counter() - t0:.0f} s",
                file=sys.stderr,
                flush=True,
            )

    try:
        one()
    except _Budget:
        pass
    finally:
        runner.stop()
    return records, time.perf_counter() - t0


def _code(r: dict) -> str:
    return "hang" if r["code"] is None else str(r["code"])


def _kind(r: dict) -> str:
    return r["case"].kind


def report(records: list[dict], wall: float, seed: int, bound_s: float) -> str:
    n = len(records)
    codes = sorted({_code(r) for r in records}, key=lambda c: (len(c), c))
    by_cmd = Counter((r["case"].command, _code(r)) for r in records)
    cmds = sorted({r["case"].command for r in records})
    rows = [
        [c] + [by_cmd[(c, k)] for k in codes] + [sum(by_cmd[(c, k)] for k in codes)] for c in cmds
    ]
    rows.append(["all"] + [sum(by_cmd[(c, k)] for c in cmds) for k in codes] + [n])
    out = [
        f"{n} cases in {wall:.0f} s (seed {seed}, per-case bound {bound_s:g} s, solver time "
        "limit 2 s). Property: exit 0/2/3/4, no traceback, no 'internal error', no temporary "
        "file left, every JSON written parses, within the bound.",
        "",
        "Exit codes by command:",
        "",
        table(["command", *[f"exit {k}" for k in codes], "cases"], rows),
        "",
    ]
    by_kind = Counter((_kind(r), _code(r)) for r in records)
    kinds = sorted({_kind(r) for r in records}, key=lambda k: (k != "clean", "+" in k, k))
    krows = [
        [k] + [by_kind[(k, c)] for c in codes] + [sum(by_kind[(k, c)] for c in codes)]
        for k in kinds
    ]
    out += [
        "Exit codes by what was hostile (`clean`: valid documents, missions and options; a "
        "mutation of the document's data or text; `options`: one or two bad values or "
        "refused combinations; `formula`: junk names, damaged text; `a+b`: two of them):",
        "",
        table(["hostile", *[f"exit {c}" for c in codes], "cases"], krows),
        "",
    ]
    slow = sorted(records, key=lambda r: -r["seconds"])[:8]
    out += [
        "Slowest cases:",
        "",
        table(
            ["s", "exit", "case"],
            [[f"{r['seconds']:.1f}", _code(r), _cell(r["case"].describe())] for r in slow],
        ),
        "",
    ]
    bad = [r for r in records if r["problems"]]
    if bad:
        out += [f"Failures: {len(bad)}", ""]
        out += [f"* {_cell(r['case'].describe())}: {'; '.join(r['problems'])}" for r in bad[:20]]
    else:
        out.append("Failures: none (every case met every property).")
    seconds = sorted(r["seconds"] for r in records)
    if seconds:
        med = seconds[len(seconds) // 2]
        out.append("")
        out.append(
            f"Case time: median {med:.2f} s, 99th percentile "
            f"{seconds[min(len(seconds) - 1, int(0.99 * len(seconds)))]:.2f} s, "
            f"max {seconds[-1]:.2f} s."
        )
    return "\n".join(out) + "\n"


def _cell(text: str, width: int = 150) -> str:
    text = text.replace("|", "\\|").replace("\n", " ")
    return text if len(text) <= width else text[: width - 3] + "..."


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=4000, help="most cases (default 4000)")
    ap.add_argument("--budget-s", type=float, default=1200.0, help="time budget (default 1200 s)")
    ap.add_argument("--seed", type=int, default=20240610, help="Hypothesis seed")
    ap.add_argument("--bound-s", type=float, default=30.0, help="per-case time bound (30 s)")
    ap.add_argument(
        "--failures",
        default=str(Path(tempfile.gettempdir()) / "petriplan-fuzz-failures.json"),
        help="write the failing cases here (JSON, to replay)",
    )
    ap.add_argument("--no-write", action="store_true", help="print only")
    args = ap.parse_args()
    records, wall = fuzz(args.cases, args.budget_s, args.seed, args.bound_s)
    body = report(records, wall, args.seed, args.bound_s)
    print(body)
    bad = [r for r in records if r["problems"]]
    Path(args.failures).write_text(
        json.dumps(
            [
                {**dataclasses.asdict(r["case"]), "problems": r["problems"], "stderr": r["stderr"]}
                for r in bad
            ],
            indent=1,
        ),
        encoding="utf-8",
    )
    print(f"{len(bad)} failing case(s) written to {args.failures}")
    if not args.no_write:
        update_section(
            "fuzz",
            "## Command-line fuzzer (`python bench/fuzz.py`)\n\n"
            + body
            + f"\nMachine: {machine()}.\n",
        )


if __name__ == "__main__":
    main()
