"""The shipped examples plan as they did before the restructuring (issue 11).

The plan files in ``tests/data/golden/`` were written by ``tests/golden/record.py`` on the code
before the package moved to one folder a stage; every command is run again here and its plan
file compared with the recorded one, key by key: status, decomposition, every robot's cells,
path and timed trajectory, objective and model sizes.  Only wall-clock times and memory peaks
may differ.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path

import pytest
from golden.cases import CASES, NEEDS_SPOT

from petriplan.cli import main

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "data" / "golden"

try:
    import spot  # noqa: F401

    HAVE_SPOT = True
except ImportError:  # pragma: no cover - Spot is in the dev extra on Linux x86-64
    HAVE_SPOT = False

VOLATILE = ("seconds", "peak_memory_mb", "memory_mb_estimated")
#: keys added to plan files after the recording, on purpose: every robot's name and type
#: (issue 12); a recorded plan's robots are the defaults r0, r1, ... of type robot
ADDED = {"name", "type"}


def differences(recorded, now, path="") -> list[str]:
    """Every place where ``now`` differs from ``recorded`` (times and memory peaks aside)."""
    if isinstance(recorded, dict) and isinstance(now, dict):
        out: list[str] = []
        for key in sorted(set(recorded) | set(now)):
            if key.endswith(VOLATILE):
                continue
            if key not in now or key not in recorded:
                out.append(f"{path}/{key}: only in {'recorded' if key in recorded else 'now'}")
                continue
            out += differences(recorded[key], now[key], f"{path}/{key}")
        return out
    if isinstance(recorded, list) and isinstance(now, list):
        if len(recorded) != len(now):
            return [f"{path}: {len(recorded)} items recorded, {len(now)} now"]
        out = []
        for i, (a, b) in enumerate(zip(recorded, now, strict=True)):
            out += differences(a, b, f"{path}[{i}]")
        return out
    if isinstance(recorded, float) or isinstance(now, float):
        if (
            isinstance(recorded, (int, float))
            and isinstance(now, (int, float))
            and math.isclose(recorded, now, rel_tol=1e-9, abs_tol=1e-7)
        ):
            return []
    elif recorded == now:
        return []
    return [f"{path}: recorded {recorded!r}, now {now!r}"]


def test_differences_sees_a_moved_point():
    recorded = {"robots": [{"path": [[1.0, 2.0]]}], "stats": {"solve_seconds": 1.0}}
    assert differences(recorded, {"robots": [{"path": [[1.0, 2.0]]}], "stats": {}}) == []
    moved = {"robots": [{"path": [[1.0, 2.001]]}], "stats": {"solve_seconds": 9.0}}
    assert differences(recorded, moved) == ["/robots[0]/path[0][1]: recorded 2.0, now 2.001"]
    assert differences({"k": 3}, {"k": 4}) == ["/k: recorded 3, now 4"]


@pytest.mark.parametrize("name", sorted(CASES))
def test_plan_is_the_recorded_one(name, tmp_path, monkeypatch):
    if name in NEEDS_SPOT and not HAVE_SPOT:
        pytest.skip("needs Spot (petriplan[ltl])")
    monkeypatch.chdir(ROOT)
    recorded = json.loads((GOLDEN / f"{name}.json").read_text())
    out = tmp_path / "plan.json"
    with contextlib.redirect_stderr(io.StringIO()):
        code = main([*CASES[name], "--out", str(out), "--quiet"])
    assert code == (3 if recorded["status"] == "infeasible" else 0)
    now = json.loads(out.read_text())
    for r, entry in enumerate(now.get("robots", [])):
        if "name" not in entry:  # routes and MovingAI plans name no robots
            continue
        assert entry.pop("name") == f"r{r}" and entry.pop("type") == "robot", entry.keys()
        assert not ADDED & set(recorded["robots"][r])
    diff = differences(recorded, now)
    assert not diff, "\n".join(diff[:20])
