"""The package's structure: one folder a stage, dependencies pointing down the road.

``tests/layering.py`` reads every import of every module from the source (imports inside
functions and under ``TYPE_CHECKING`` included) and checks it against :data:`LAYERS`: no import
upwards, no import cycle, no private name imported across modules, at most three modules loose
at the top, no function over 100 lines.  The checker itself is tested on a temporary tree.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from layering import layer_of, scan, violations

ROOT = Path(__file__).resolve().parent.parent / "petriplan"

#: the road, bottom first (docs/architecture.md); a module may import only from its own layer
#: or an earlier one.  Nested entries (planners.result before planners.boolean ...) order the
#: parts of a stage.
LAYERS = [
    "petriplan.errors",
    "petriplan.files",
    "petriplan.spec",
    "petriplan.scenario",
    "petriplan.geometry",
    "petriplan.petri",
    "petriplan.solve",
    "petriplan.planners",
    "petriplan.planners.result",
    "petriplan.planners.boolean",
    "petriplan.planners.teams",
    "petriplan.planners.temporal",
    "petriplan.planners.timed",
    "petriplan.planners.branching",
    "petriplan.paths",
    "petriplan.verify",
    "petriplan.io",
    "petriplan.drone",
    "petriplan.crtp",
    "petriplan.pipeline",
    "petriplan.viz",
    "petriplan.sweep",
    "petriplan.cli",
    "petriplan.studio",
]


def test_the_package_keeps_its_layers():
    problems = violations(ROOT, LAYERS)
    assert not problems, "\n".join(problems)


def test_every_subpackage_is_a_layer():
    packages = {m.name for m in scan(ROOT).values() if m.is_package and m.name != "petriplan"}
    top_level = {p for p in packages if p.count(".") == 1}
    assert top_level <= set(LAYERS), sorted(top_level - set(LAYERS))
    assert layer_of("petriplan.planners.boolean.hard", LAYERS) == LAYERS.index(
        "petriplan.planners.boolean"
    )


def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "pkg"
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
    return root


TREE_LAYERS = ["pkg.low", "pkg.high"]
GOOD = {
    "__init__.py": "",
    "low/__init__.py": "from pkg.low.a import f\n",
    "low/a.py": "def f():\n    return 1\n",
    "high/__init__.py": "",
    "high/b.py": "from pkg.low import f\nfrom pkg.low.a import f as g\n",
}


def test_the_checker_passes_a_good_tree(tmp_path):
    assert violations(_tree(tmp_path, GOOD), TREE_LAYERS) == []


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        # a reverse import, at the top of a module
        ({"low/a.py": "from pkg.high.b import g\n"}, "imports upwards from pkg.high.b"),
        # ... and hidden inside a function
        ({"low/a.py": "def f():\n    import pkg.high.b\n"}, "imports upwards from pkg.high.b"),
        # ... and under TYPE_CHECKING
        (
            {
                "low/a.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                "    from pkg.high import b\n"
            },
            "imports upwards from pkg.high.b",
        ),
        ({"high/b.py": "from pkg.low.a import _hidden\n"}, "private name _hidden"),
        ({"high/b.py": "from pkg.low import _impl\n", "low/_impl.py": ""}, "private module"),
        (
            {"low/c.py": "from pkg.low.d import x\n", "low/d.py": "from pkg.low.c import y\n"},
            "import cycle: pkg.low.c -> pkg.low.d",
        ),
        ({"low/a.py": "def f():\n" + "    x = 1\n" * 100}, "f has 101 lines"),
        ({"stray.py": ""}, "module pkg.stray belongs to no layer"),
        ({"high/b.py": "from pkg.low.nothing import x\n"}, "does not exist"),
    ],
)
def test_the_checker_sees_a_broken_rule(tmp_path, change, expected):
    problems = violations(_tree(tmp_path, {**GOOD, **change}), TREE_LAYERS)
    assert any(expected in p for p in problems), problems


def test_the_checker_counts_loose_modules(tmp_path):
    files = {**GOOD, **{f"m{i}.py": "" for i in range(4)}, "errors.py": ""}
    layers = [*TREE_LAYERS, "pkg.errors", *(f"pkg.m{i}" for i in range(4))]
    assert violations(_tree(tmp_path, files), layers, max_loose=4) == []
    problems = violations(_tree(tmp_path, files), layers, max_loose=3)
    assert any("4 modules loose at the top" in p for p in problems), problems


# What actually gets loaded: a stage must not pull in later stages or heavy branches when it is
# imported (the AST check above covers the source; this covers the import machinery too).
FORBIDDEN = {
    "petriplan.spec": ["petriplan.scenario", "petriplan.geometry", "petriplan.solve"],
    "petriplan.scenario": ["petriplan.geometry", "petriplan.petri", "petriplan.solve"],
    "petriplan.geometry": ["petriplan.petri", "petriplan.solve", "petriplan.planners"],
    "petriplan.solve": ["petriplan.geometry", "petriplan.petri", "petriplan.planners"],
    "petriplan.planners.boolean": ["petriplan.paths", "petriplan.viz", "matplotlib"],
    "petriplan.verify": ["petriplan.geometry", "petriplan.petri", "petriplan.solve"],
    "petriplan.pipeline": ["petriplan.viz", "petriplan.cli", "matplotlib"],
    "petriplan": ["numpy", "petriplan.scenario", "petriplan.cli"],
}


@pytest.mark.parametrize("module", sorted(FORBIDDEN))
def test_importing_a_stage_loads_no_later_stage(module):
    code = (
        f"import importlib, json, sys; importlib.import_module({module!r}); "
        "print(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout)
    bad = [m for m in loaded for f in FORBIDDEN[module] if m == f or m.startswith(f + ".")]
    assert not bad, f"{module} imports {bad}"
