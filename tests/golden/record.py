"""Record the golden plan files: ``.venv/bin/python tests/golden/record.py [NAME ...]``.

Run it only when a change of plans is intended (and say so in the commit); the plan files it
writes are what ``tests/test_golden.py`` holds every later version to.
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from golden.cases import CASES  # noqa: E402

OUT = ROOT / "tests" / "data" / "golden"


def record(name: str) -> int:
    from petriplan.cli import main

    OUT.mkdir(parents=True, exist_ok=True)
    target = OUT / f"{name}.json"
    with contextlib.redirect_stderr(io.StringIO()):
        code = main([*CASES[name], "--out", str(target), "--quiet"])
    return code


def main() -> int:
    os.chdir(ROOT)
    names = sys.argv[1:] or list(CASES)
    for name in names:
        code = record(name)
        print(f"{name:24s} exit {code}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
