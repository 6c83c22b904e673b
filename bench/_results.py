"""Shared helpers for the benchmark scripts: machine info and bench/RESULTS.md sections."""

from __future__ import annotations

import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from petriplan.files.atomic import write_text  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "RESULTS.md"
HEADER = (
    "# Benchmark results\n\n"
    "Each section is written by its script in `bench/`; rerun it to refresh.\n"
)


def machine() -> str:
    import numpy

    try:
        import highspy

        hv = getattr(highspy, "__version__", None) or "installed"
    except ImportError:  # pragma: no cover
        hv = "missing"
    cpu = platform.processor() or platform.machine()
    return (
        f"{os.cpu_count()} cores ({cpu}), Python {platform.python_version()}, "
        f"numpy {numpy.__version__}, highspy {hv}"
    )


def update_section(name: str, body: str) -> None:
    """Replace (or append) the section between the ``name`` markers, atomically."""
    begin, end = f"<!-- BEGIN {name} -->", f"<!-- END {name} -->"
    text = RESULTS.read_text() if RESULTS.exists() else HEADER
    block = f"{begin}\n{body.rstrip()}\n{end}"
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
    if pattern.search(text):
        text = pattern.sub(lambda _m: block, text)
    else:
        text = text.rstrip() + "\n\n" + block + "\n"
    write_text(RESULTS, text)


def table(headers: list[str], rows: list[list]) -> str:
    cells = [[str(c) for c in r] for r in rows]
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in cells]
    return "\n".join(out)


def run_worker(script: str, spec: dict, timeout: float) -> dict:
    """Run ``script --worker SPEC`` in a fresh process (its peak memory and imports are its
    own) and read the JSON object it prints last; a timeout or a crash is a status."""
    t0 = time.perf_counter()
    try:
        out = subprocess.run(
            [sys.executable, script, "--worker", json.dumps(spec)],
            capture_output=True,
            text=True,
            timeout=timeout,
            cwd=Path(__file__).resolve().parent.parent,
        )
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "seconds": time.perf_counter() - t0}
    if out.returncode != 0:
        last = out.stderr.strip().splitlines()[-1:] or ["?"]
        return {"status": f"error: {last[0][:100]}"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def bench_parser(baseline_time_s: float) -> Any:
    """The options every side-by-side benchmark has: ``--worker`` (one measurement, run by
    :func:`run_worker`), ``--quick``, ``--no-write`` and ``--baseline-time``."""
    import argparse

    ap = argparse.ArgumentParser()
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--baseline-time", type=float, default=baseline_time_s)
    return ap


def served_worker(args: Any, worker: Any) -> bool:
    """Run the measurement ``--worker`` asks for and print its JSON (True), or do nothing."""
    if not args.worker:
        return False
    print(json.dumps(worker(json.loads(args.worker))))
    return True
