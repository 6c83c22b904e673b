"""Start-up time of the ``petriplan`` command, as whole processes, before and after a change.

Each command runs as a fresh ``python -m petriplan ...`` process, N times; the script reports the
median and the fastest wall time, side by side with the same commands run from a checkout of an
earlier commit (``--base``, extracted with ``git archive`` into a temporary folder and put first
on ``PYTHONPATH``; the same interpreter and packages run both).  The runs of the two trees are
interleaved so that a busy machine slows both alike.  The last column names the heavy packages
each command imports in the current tree.  Bytecode is compiled once (a warm-up run, not
counted) and cached in the temporary folder, as an installed package has it.

    python bench/startup.py [-n N] [--base REV] [--no-write]

Prints a table and replaces the ``startup`` section of ``bench/RESULTS.md``
(``bench/_results.update_section``).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path

from _results import machine, table, update_section  # noqa: E402  (puts the repo on the path)

ROOT = Path(__file__).resolve().parent.parent
#: the last commit before the command line imported lazily
DEFAULT_BASE = "6a8db64"
HEAVY = ("numpy", "scipy", "shapely", "matplotlib", "numba", "cflib", "highspy", "networkx", "yaml")

#: the floor of a Boolean plan: the packages its stages need (numpy, scipy.sparse and its
#: graph algorithms, shapely, HiGHS, a YAML reader), imported and nothing else
PLAN_FLOOR = "import numpy, scipy.sparse.csgraph, shapely, highspy, yaml"
SEED = str(ROOT / "examples" / "seed.yaml")

#: (label, the interpreter's arguments, petriplan's arguments or None)
COMMANDS = [
    ("python -c pass (the interpreter alone)", ["-c", "pass"], None),
    (f"python -c '{PLAN_FLOOR}'", ["-c", PLAN_FLOOR], None),
    ("petriplan --version", None, ["--version"]),
    ("petriplan plan --help", None, ["plan", "--help"]),
    ("petriplan verify --help", None, ["verify", "--help"]),
    ("petriplan plan examples/seed.yaml", None, ["plan", SEED]),
]

#: runs the command line in-process and then names the heavy packages it imported
_PROBE = (
    "import sys\n"
    "from petriplan.cli import main\n"
    "import contextlib, io\n"
    "with contextlib.redirect_stdout(io.StringIO()):\n"
    "    main(sys.argv[1:])\n"
    f"heavy = {{m.split('.')[0] for m in sys.modules}} & {set(HEAVY)!r}\n"
    "print(' '.join(sorted(heavy)) or 'none', file=sys.stderr)\n"
)


def checkout(rev: str, dest: Path) -> Path:
    """The ``petriplan`` package of commit ``rev``, extracted under ``dest``."""
    data = subprocess.run(
        ["git", "-C", str(ROOT), "archive", "--format=tar", rev, "petriplan"],
        check=True,
        capture_output=True,
    ).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        if hasattr(tarfile, "data_filter"):
            tar.extractall(dest, filter="data")
        else:  # pragma: no cover - Pythons before 3.11.4
            tar.extractall(dest)
    return dest


def command(python_args: list[str] | None, args: list[str] | None) -> list[str]:
    if args is None:
        return [sys.executable, *(python_args or [])]
    return [sys.executable, "-m", "petriplan", *args]


def env_for(pythonpath: Path, pycache: Path) -> dict[str, str]:
    """Run from ``pythonpath``, with bytecode cached under ``pycache`` (as an installation
    caches it), even where the calling environment sets ``PYTHONDONTWRITEBYTECODE``."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pythonpath)
    env["PYTHONPYCACHEPREFIX"] = str(pycache)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env.pop("PYTHONSTARTUP", None)
    return env


def once(cmd: list[str], env: dict[str, str], cwd: str) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, timeout=300)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited with {proc.returncode}:\n{proc.stderr.decode()}")
    return dt


def heavy_imports(args: list[str] | None, env: dict[str, str], cwd: str) -> str:
    if args is None:
        return "-"
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE, *args],
        env=env,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    return lines[-1] if proc.returncode == 0 and lines else "(probe failed)"


def fmt(seconds: float) -> str:
    return f"{seconds:.3f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=5, help="runs of each command in each tree (5)")
    ap.add_argument("--base", default=DEFAULT_BASE, help=f"the earlier commit ({DEFAULT_BASE})")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    opts = ap.parse_args()

    with tempfile.TemporaryDirectory(prefix="petriplan-startup-") as tmp:
        base = checkout(opts.base, Path(tmp) / "base")
        run_dir = Path(tmp) / "cwd"  # plans write nothing by default; run away from the repo
        run_dir.mkdir()
        trees = {
            "before": env_for(base, Path(tmp) / "pyc-before"),
            "after": env_for(ROOT, Path(tmp) / "pyc-after"),
        }
        for env in trees.values():  # warm-up, not counted: compiles and caches the bytecode
            for _label, python_args, args in COMMANDS:
                once(command(python_args, args), env, str(run_dir))
        times: dict[tuple[str, str], list[float]] = {}
        for label, python_args, args in COMMANDS:
            for _ in range(opts.n):
                for tree, env in trees.items():
                    dt = once(command(python_args, args), env, str(run_dir))
                    times.setdefault((label, tree), []).append(dt)
        after = trees["after"]
        heavy = {label: heavy_imports(args, after, str(run_dir)) for label, _p, args in COMMANDS}

    rows = []
    for label, _python_args, _args in COMMANDS:
        b, a = times[(label, "before")], times[(label, "after")]
        bm, am = statistics.median(b), statistics.median(a)
        rows.append(
            [
                f"`{label}`",
                fmt(bm),
                fmt(min(b)),
                fmt(am),
                fmt(min(a)),
                f"{bm / am:.1f}x",
                heavy[label],
            ]
        )
    headers = [
        "command",
        "before median s",
        "before min s",
        "after median s",
        "after min s",
        "speed-up",
        "heavy packages imported (after)",
    ]
    tab = table(headers, rows)
    print(tab)
    if opts.no_write:
        return
    body = (
        "## Start-up time (`bench/startup.py`)\n\n"
        f"Machine: {machine()}.  Whole processes (`python -m petriplan ...`), {opts.n} runs "
        f"each, interleaved; before = commit `{opts.base}`, after = the working tree, same "
        "interpreter and packages, bytecode cached (one warm-up run each, not counted).\n\n"
        + tab
        + "\n"
    )
    update_section("startup", body)


if __name__ == "__main__":
    main()
