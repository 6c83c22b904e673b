"""Scenarios and missions as the studio handles them, with the command line's own checks.

Every check here is the library's (``scenario_from_dict``, the mission parsers) and every
message is worded as ``petriplan`` prints it (:func:`petriplan.cli.flags.error_text`), so the
browser shows, next to the field, what the command line would say for the same file.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml

from petriplan.cli.flags import error_text, flag_wording
from petriplan.errors import InputError, OptionalDependencyError, ScenarioError, SpecError
from petriplan.files.documents import MAX_DOCUMENT_BYTES, load_document
from petriplan.files.text import read_text
from petriplan.scenario import scenario_from_dict
from petriplan.studio.folder import Folder

__all__ = [
    "MISSION_KINDS",
    "check_document",
    "check_mission",
    "error_info",
    "import_movingai",
    "parse_scenario",
    "read_scenario",
    "scenario_yaml",
]

#: the missions the studio's formula box takes -> the ``plan`` flag that gives them
MISSION_KINDS = {"boolean": "--spec", "ltl": "--ltl", "regex": "--regex", "omega": "--omega-regex"}
#: a map imported from MovingAI keeps at most this many robots
MAX_IMPORTED_AGENTS = 500


def error_info(exc: BaseException) -> dict[str, Any]:
    """``{"error", "field", "line", "column"}`` of an exception, the message as the command
    line prints it (after ``petriplan: error:``)."""
    if isinstance(exc, InputError):
        return {
            "error": error_text(exc),
            "field": exc.field,
            "line": exc.line,
            "column": getattr(exc, "column", None),
        }
    if isinstance(exc, OptionalDependencyError):
        return {"error": flag_wording(str(exc)), "field": None, "line": None, "column": None}
    return {"error": str(exc), "field": None, "line": None, "column": None}


def _kind_of(name: str) -> Literal["json", "yaml"]:
    return "json" if name.lower().endswith(".json") else "yaml"


def _described(scenario: Any, name: str, document: Any) -> dict[str, Any]:
    return {
        "name": name,
        "document": _plain(document),
        "dim": int(scenario.dim),
        "warnings": [str(w) for w in scenario.warnings],
        "regions": list(scenario.region_names),
        "robots": int(scenario.n_robots),
    }


def _plain(value: Any) -> Any:
    """``value`` as JSON can hold it (YAML dates and the like become text)."""
    return json.loads(json.dumps(value, default=str, allow_nan=False))


def parse_scenario(text: str, name: str) -> dict[str, Any]:
    """A scenario file's text (YAML or JSON by ``name``'s suffix) parsed and validated.

    Raises
    ------
    ScenarioError
        With the file name, the field and the line, as ``petriplan plan NAME`` says it.
    """
    data, lines = load_document(text, name, kind=_kind_of(name), error=ScenarioError)
    scenario = scenario_from_dict(data, source=name, lines=lines, default_name=Path(name).stem)
    return _described(scenario, name, data)


def read_scenario(folder: Folder, name: str) -> dict[str, Any]:
    """The folder's file ``name`` parsed and validated (:func:`parse_scenario`)."""
    path = folder.path_of(name)
    if not path.is_file():
        raise FileNotFoundError(name)
    if path.stat().st_size > MAX_DOCUMENT_BYTES:
        raise ScenarioError(f"the file has more than {MAX_DOCUMENT_BYTES:,} bytes", source=name)
    return parse_scenario(read_text(path, ScenarioError), name)


def check_document(document: Any, name: str) -> dict[str, Any]:
    """``{"ok": true, ...}`` for a document that validates, else ``{"ok": false, "error",
    "field", "line"}`` with the command line's message."""
    try:
        scenario = scenario_from_dict(document, source=name, default_name=Path(name).stem)
    except InputError as exc:
        return {"ok": False, **error_info(exc)}
    return {"ok": True, **_described(scenario, name, document)}


class _FlowLists(yaml.SafeDumper):
    """Lists of numbers on one line (``[1, 2]``), the rest in block style."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flat = all(isinstance(v, (int, float, str)) and not isinstance(v, bool) for v in data)
    points = all(isinstance(v, list) and len(v) <= 3 for v in data) and len(data) <= 12
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat or points)


_FlowLists.add_representer(list, _represent_list)


def scenario_yaml(document: Mapping[str, Any]) -> str:
    """The scenario document as a YAML file (keys in their order, points on one line)."""
    return yaml.dump(
        dict(document), Dumper=_FlowLists, sort_keys=False, allow_unicode=True, width=100
    )


def _token_length(text: str, column: int | None) -> int:
    if column is None or not 1 <= column <= len(text):
        return 1
    m = re.match(r"[A-Za-z0-9_@.]+", text[column - 1 :])
    return len(m.group(0)) if m else 1


def check_mission(
    kind: str,
    text: str,
    regions: Sequence[str],
    robots: Sequence[str] = (),
    types: Sequence[str] = (),
) -> dict[str, Any]:
    """Parse a mission against the scenario's names: ``{"ok": true, "regions_used"}`` or
    ``{"ok": false, "error", "column", "length"}`` (the parser's 1-based column)."""
    flag = MISSION_KINDS.get(kind)
    if flag is None:
        raise InputError(f"unknown mission kind '{kind}' (choose {', '.join(MISSION_KINDS)})")
    source = flag.lstrip("-").replace("-", "_")
    try:
        used = _parse(kind, text, list(regions), list(robots), list(types), source)
    except SpecError as exc:
        info = error_info(exc)
        return {**info, "ok": False, "length": _token_length(text, exc.column)}
    except (InputError, OptionalDependencyError) as exc:
        return {**error_info(exc), "ok": False, "length": 1}
    return {"ok": True, "regions_used": sorted(used)}


def _parse(
    kind: str, text: str, regions: list[str], robots: list[str], types: list[str], source: str
) -> set[str]:
    """The regions a mission names, parsed by its own parser (``Y1@NAME`` counts as Y1)."""
    mission: Any
    if kind == "boolean":
        from petriplan.spec.boolean import parse, regions_used

        return set(regions_used(parse(text, regions, source=source, robots=robots, types=types)))
    if kind == "ltl":
        from petriplan.spec.ltl import parse_ltl

        mission = parse_ltl(text, regions, source=source, robots=robots, types=types)
    elif kind == "regex":
        from petriplan.spec.regex import parse_regex

        mission = parse_regex(text, regions, source=source, robots=robots, types=types)
    else:
        from petriplan.spec.omega import parse_omega_regex

        mission = parse_omega_regex(text, regions, source=source, robots=robots, types=types)
    return {p.split("@")[0] for p in mission.propositions}


def _blocked_boxes(free: np.ndarray) -> list[list[float]]:
    """The blocked cells of a grid as few rectangles ``[x0, y0, x1, y1]`` (row runs, merged
    with the identical runs of the rows below); row 0 is the top of the map (y = height)."""
    height = free.shape[0]
    open_runs: dict[tuple[int, int], int] = {}  # (c0, c1) -> first row
    boxes: list[list[float]] = []

    def close(c0: int, c1: int, r0: int, r1: int) -> None:
        boxes.append([float(c0), float(height - r1), float(c1), float(height - r0)])

    for r in range(height + 1):
        runs: set[tuple[int, int]] = set()
        if r < height:
            row = ~free[r]
            edges = np.flatnonzero(np.diff(np.concatenate(([0], row.astype(np.int8), [0]))))
            runs = {(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)}
        for run in [k for k in open_runs if k not in runs]:
            close(run[0], run[1], open_runs.pop(run), r)
        for run in runs:
            open_runs.setdefault(run, r)
    return boxes


def import_movingai(map_text: str, scen_text: str | None, agents: int, name: str) -> dict[str, Any]:
    """A MovingAI ``.map`` (and ``.scen``) as a scenario document: the map's box as the
    workspace, blocked cells merged into box obstacles, the first ``agents`` starts as robots,
    their goals as regions ``G0, G1...`` and the mission that every goal ends occupied; the
    grid decomposition with unit cells."""
    from petriplan.io.movingai import parse_map, parse_scen

    if not 1 <= agents <= MAX_IMPORTED_AGENTS:
        raise InputError(f"agents must be 1 to {MAX_IMPORTED_AGENTS}", field="agents")
    grid = parse_map(map_text, source=f"{name}.map", name=name)
    h, w = grid.height, grid.width
    doc: dict[str, Any] = {
        "name": name,
        "workspace": [0, 0, w, h],
        "decomposition": {"method": "grid", "cell_size": 1},
        "obstacles": [{"box": b} for b in _blocked_boxes(grid.free)],
    }
    if scen_text:
        scen = parse_scen(scen_text, source=f"{name}.scen", grid=grid)
        n = min(agents, scen.n_agents)

        def centre(xy: np.ndarray) -> list[float]:
            return [float(xy[0]) + 0.5, float(h - xy[1]) - 0.5]

        doc["regions"] = {
            f"G{i}": {"box": [float(g[0]), float(h - g[1] - 1), float(g[0] + 1), float(h - g[1])]}
            for i, g in enumerate(scen.goal_xy[:n])
        }
        doc["robots"] = [centre(s) for s in scen.start_xy[:n]]
        doc["spec"] = " & ".join(f"final(G{i})" for i in range(n))
    else:
        ys, xs = np.nonzero(grid.free)
        if len(xs) == 0:
            raise InputError("the map has no free cell", source=f"{name}.map")
        doc["robots"] = [[float(xs[0]) + 0.5, float(h - ys[0]) - 0.5]]
    if not all(math.isfinite(v) for b in doc["obstacles"] for v in b["box"]):
        raise InputError("the map gives non-finite coordinates", source=f"{name}.map")
    return check_document(doc, f"{name}.yaml") | {"name": f"{name}.yaml", "document": doc}
