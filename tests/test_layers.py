"""Dependencies point down the road: no stage imports a later one."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

# stage -> packages it must never import (directly or indirectly)
FORBIDDEN = {
    "petriplan.spec": [
        "petriplan.geometry",
        "petriplan.petri",
        "petriplan.solve",
        "petriplan.planners",
        "petriplan.paths",
        "petriplan.viz",
        "petriplan.cli",
        "petriplan.drone",
        "petriplan.crtp",
    ],
    "petriplan.scenario": [
        "petriplan.geometry",
        "petriplan.petri",
        "petriplan.solve",
        "petriplan.planners",
        "petriplan.viz",
        "petriplan.cli",
    ],
    "petriplan.geometry": [
        "petriplan.petri",
        "petriplan.solve",
        "petriplan.planners",
        "petriplan.paths",
        "petriplan.viz",
        "petriplan.cli",
        "petriplan.drone",
    ],
    "petriplan.petri": [
        "petriplan.solve",
        "petriplan.planners",
        "petriplan.paths",
        "petriplan.viz",
        "petriplan.cli",
    ],
    "petriplan.solve": [
        "petriplan.geometry",
        "petriplan.petri",
        "petriplan.planners",
        "petriplan.viz",
        "petriplan.cli",
    ],
    "petriplan.planners": ["petriplan.paths", "petriplan.viz", "petriplan.cli", "matplotlib"],
    "petriplan.paths": ["petriplan.planners", "petriplan.viz", "petriplan.cli"],
    "petriplan.verify": [
        "petriplan.geometry",
        "petriplan.petri",
        "petriplan.planners",
        "petriplan.solve",
        "petriplan.viz",
        "petriplan.cli",
    ],
    "petriplan.pipeline": ["petriplan.viz", "petriplan.cli", "matplotlib"],
}


@pytest.mark.parametrize("module", sorted(FORBIDDEN))
def test_stage_does_not_import_later_stages(module):
    code = (
        f"import importlib, json, sys; importlib.import_module({module!r}); "
        "print(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout)
    bad = [m for m in loaded for f in FORBIDDEN[module] if m == f or m.startswith(f + ".")]
    assert not bad, f"{module} imports {bad}"


def test_no_print_in_library_code():
    """Only cli/ prints; library modules never call print()."""
    import ast
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent / "petriplan"
    offenders = []
    for path in root.rglob("*.py"):
        if "cli" in path.relative_to(root).parts:
            continue
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "print":
                offenders.append(f"{path.relative_to(root)}:{node.lineno}")
    assert not offenders, offenders
