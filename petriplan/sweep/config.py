"""Sweep files: what to run, read and checked, and the runs they stand for.

A sweep file (YAML or JSON) has the sections ``generator`` (``kind: random`` or
``kind: movingai`` and its parameters), ``mission`` (a template, :mod:`~petriplan.sweep.missions`),
``planner`` (options), ``limits`` (per run: ``time``, ``memory_mb``, ``grace``), and ``repeat``
and ``seed``.  Every parameter given as a list (or as a range ``{from: A, to: B, step: S}``,
``to`` included) is an *axis*; the runs are the cartesian product of the axes (the last axis
varying fastest), each repeated ``repeat`` times: repetition ``r`` (0-based) of every point has
the seed ``seed + r``, so that points that differ only in the planner or the mission plan the
same environments.  A run's key is a stable hash of its parameters and its seed
(:func:`run_key`): the results table keeps one row a key, and a restarted sweep skips the keys
it has.  docs/sweep.md describes every field.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from petriplan.errors import InputError
from petriplan.files.documents import Lines, read_document

__all__ = [
    "KINDS",
    "LIMIT_COLUMNS",
    "RunTask",
    "Sweep",
    "SweepError",
    "load_sweep",
    "parse_sweep",
    "run_key",
]

#: the generators a sweep names
KINDS = ("random", "movingai")
#: the columns of the ``limits`` section (``limits.time`` is the column ``limit_time`` ...)
LIMIT_COLUMNS = {"time": "limit_time", "memory_mb": "limit_memory_mb", "grace": "limit_grace"}
#: the runs a sweep may have (a guard against a product that explodes)
MAX_RUNS = 1_000_000
TOP_KEYS = ("name", "generator", "mission", "planner", "limits", "repeat", "seed")


class SweepError(InputError):
    """A sweep file that cannot be read or has a wrong field."""


Check = Callable[[Any, str], Any]  # (value, field) -> the normalised value, or SweepError


def _fail(what: str, field: str, value: Any) -> SweepError:
    return SweepError(f"{what}, not {value!r}", field=field)


def _number(lo: float, *, strict: bool, whole: bool = False, none: bool = False) -> Check:
    def check(v: Any, field: str) -> Any:
        if v is None and none:
            return None
        kind = "a whole number" if whole else "a number"
        bound = f"{'>' if strict else '>='} {lo:g}"
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise _fail(f"expected {kind} {bound}{' or null' if none else ''}", field, v)
        if whole and int(v) != v:
            raise _fail(f"expected {kind} {bound}", field, v)
        if v < lo or (strict and v == lo):
            raise _fail(f"expected {kind} {bound}", field, v)
        return int(v) if whole else float(v)

    return check


def _choice(options: tuple[str, ...], none: bool = False) -> Check:
    def check(v: Any, field: str) -> Any:
        if v is None and none:
            return None
        if v not in options:
            raise _fail(f"expected one of {', '.join(options)}", field, v)
        return v

    return check


def _flag(v: Any, field: str) -> bool:
    if not isinstance(v, bool):
        raise _fail("expected true or false", field, v)
    return v


def _pair(v: Any, field: str) -> list[float]:
    ok = isinstance(v, list) and len(v) == 2
    vals = [_number(0, strict=True)(x, f"{field}[{i}]") for i, x in enumerate(v)] if ok else []
    if not ok or vals[0] > vals[1]:
        raise _fail("expected [LOW, HIGH], two positive numbers with LOW <= HIGH", field, v)
    return vals


def _optional_path(v: Any, field: str) -> str | None:
    return None if v is None else _path(v, field)


def _path(v: Any, field: str) -> str:
    if not isinstance(v, str) or not v.strip():
        raise _fail("expected a file path", field, v)
    if not Path(v).expanduser().is_file():
        raise SweepError(
            f"no such file: {v} (relative paths start at the current directory)", field=field
        )
    return v


POSITIVE = _number(0, strict=True)
POSITIVE_OR_NONE = _number(0, strict=True, none=True)
COUNT = _number(0, strict=False, whole=True)
AT_LEAST_ONE = _number(1, strict=False, whole=True)
AT_LEAST_ONE_OR_NONE = _number(1, strict=False, whole=True, none=True)

#: generator parameters: name -> (check, default); MISSING marks a required one
MISSING = object()
RANDOM_KEYS: dict[str, tuple[Check, Any]] = {
    "width": (POSITIVE, 20.0),
    "height": (POSITIVE, 10.0),
    "n_obstacles": (COUNT, 4),
    "n_regions": (COUNT, 4),
    "n_robots": (AT_LEAST_ONE, 2),
    "obstacle_size": (_pair, [0.8, 2.5]),
    "region_radius": (POSITIVE, 1.0),
    "axis_aligned": (_flag, False),
    "snap": (POSITIVE_OR_NONE, None),
}
MOVINGAI_KEYS: dict[str, tuple[Check, Any]] = {
    "map": (_path, MISSING),
    "scen": (_optional_path, None),
    "agents": (AT_LEAST_ONE, MISSING),
    "select": (_choice(("seeded", "first")), "seeded"),
}
#: limits: per run wall clock (s), address space (MiB), and the grace before a kill (s)
LIMIT_KEYS: dict[str, tuple[Check, Any]] = {
    "time": (POSITIVE, 60.0),
    "memory_mb": (POSITIVE_OR_NONE, 4096.0),
    "grace": (_number(0, strict=False), 5.0),
}


def _planner_keys(kind: str) -> dict[str, tuple[Check, Any]]:
    """The planner options of a generator: name -> (check, default)."""
    from petriplan.paths.optimize import OBJECTIVES

    common: dict[str, tuple[Check, Any]] = {
        "collisions": (_choice(("soft", "hard")), "soft" if kind == "random" else "hard"),
        "time_limit": (POSITIVE_OR_NONE, None),
    }
    if kind == "movingai":
        from petriplan.planners.teams.swap import GRID_METHODS
        from petriplan.planners.teams.tapf import SOLVERS

        return {
            **common,
            "method": (_choice(GRID_METHODS), "stages"),
            "solver": (_choice(SOLVERS), "network"),
            "retime": (_flag, True),
        }
    from petriplan.geometry import METHODS as DECOMPOSITIONS
    from petriplan.planners.boolean.options import FORMULATIONS

    return {
        **common,
        "decomposition": (_choice(DECOMPOSITIONS), "triangular"),
        "cell_size": (POSITIVE_OR_NONE, None),
        "max_cells": (AT_LEAST_ONE_OR_NONE, None),
        "k": (AT_LEAST_ONE_OR_NONE, None),
        "k_max": (AT_LEAST_ONE_OR_NONE, None),
        "stages": (AT_LEAST_ONE_OR_NONE, None),
        "mip_gap": (_number(0, strict=False, none=True), None),
        "formulation": (_choice(FORMULATIONS, none=True), None),
        "smooth": (_choice(OBJECTIVES), "midpoint"),
        "radius": (_number(0, strict=False, none=True), None),
    }


@dataclass(frozen=True)
class RunTask:
    """One run of a sweep: what a worker needs, and nothing it must look up.

    Parameters
    ----------
    key : str
        :func:`run_key` of ``params`` and ``seed``.
    point, rep : int
        The point's index in the product and the repetition.
    seed : int
        The generator's seed.
    kind : str
        The generator (:data:`KINDS`).
    params : dict
        Column -> value: every generator parameter, ``mission``, the planner options and
        the limits (``limit_time``, ...), as the table writes them.
    axes : tuple of str
        The columns that vary.
    files : dict
        The absolute paths of the run's files (``map``, ``scen`` when given), for the workers.
    """

    key: str
    point: int
    rep: int
    seed: int
    kind: str
    params: dict[str, Any]
    axes: tuple[str, ...]
    files: dict[str, str]


@dataclass(frozen=True)
class Sweep:
    """A sweep file, checked: the fixed values and the axes of every column.

    Parameters
    ----------
    source : str
        The file.
    name : str
        The sweep's name.
    kind : str
        The generator.
    values : dict
        Column -> its values (one for a fixed parameter, several for an axis), in the file's
        order.
    axes : tuple of str
        The columns with several values.
    repeat, seed : int
        Repetitions of every point, and the first repetition's seed.
    """

    source: str
    name: str
    kind: str
    values: dict[str, tuple[Any, ...]]
    axes: tuple[str, ...]
    repeat: int
    seed: int

    @property
    def n_points(self) -> int:
        """Points of the product."""
        return math.prod(len(v) for v in self.values.values())

    @property
    def n_runs(self) -> int:
        """Runs: points times repetitions."""
        return self.n_points * self.repeat

    def runs(self) -> list[RunTask]:
        """Every run, point by point (the last axis fastest), repetitions innermost."""
        names = list(self.values)
        out = []
        combos = itertools.product(*(self.values[n] for n in names))
        for point, combo in enumerate(combos):
            params = dict(zip(names, combo, strict=True))
            files = {
                k: str(Path(params[k]).expanduser().resolve())
                for k in ("map", "scen")
                if params.get(k) is not None
            }
            for rep in range(self.repeat):
                seed = self.seed + rep
                key = run_key(self.kind, params, seed)
                out.append(RunTask(key, point, rep, seed, self.kind, params, self.axes, files))
        return out


def run_key(kind: str, params: Mapping[str, Any], seed: int) -> str:
    """A stable hash (16 hex digits) of a run's generator, parameters and seed."""
    text = json.dumps({"kind": kind, "params": params, "seed": seed}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _is_range(v: Any) -> bool:
    return isinstance(v, dict) and set(v) >= {"from", "to"} and set(v) <= {"from", "to", "step"}


def _expand_range(v: dict[str, Any], field: str) -> list[Any]:
    lo, hi, step = v["from"], v["to"], v.get("step", 1)
    nums = (lo, hi, step)
    if any(isinstance(x, bool) or not isinstance(x, int | float) for x in nums):
        raise _fail("expected numbers in {from: A, to: B, step: S}", field, v)
    if not step > 0 or hi < lo:
        raise _fail("expected from <= to and step > 0", field, v)
    count = int(math.floor((hi - lo) / step + 1e-9)) + 1
    if count > MAX_RUNS:
        raise _fail(f"a range of more than {MAX_RUNS} values", field, v)
    whole = all(isinstance(x, int) for x in nums)
    return [lo + i * step if whole else round(lo + i * step, 12) for i in range(count)]


def _axis_values(name: str, raw: Any, check: Check, field: str) -> tuple[Any, ...]:
    """The values of one parameter: a list or a range is an axis, anything else one value
    (a pair-valued parameter, ``obstacle_size``, is an axis when it is a list of pairs)."""
    pair = check is _pair
    if _is_range(raw):
        items = _expand_range(raw, field)
    elif isinstance(raw, list) and (not pair or (raw and isinstance(raw[0], list))):
        if not raw:
            raise SweepError("an empty list of values", field=field)
        items = raw
    else:
        return (check(raw, field),)
    vals = tuple(check(v, f"{field}[{i}]") for i, v in enumerate(items))
    if len(set(map(json.dumps, vals))) < len(vals):
        raise SweepError(f"repeated values in {name}'s list", field=field)
    return vals


def _section(
    data: Any, section: str, keys: Mapping[str, tuple[Check, Any]], skip: tuple[str, ...] = ()
) -> dict[str, tuple[Any, ...]]:
    """The columns of one section (a mapping) of the sweep file, checked."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise SweepError(f"expected a mapping, not {type(data).__name__}", field=section)
    for name in data:
        if name not in keys and name not in skip:
            near = difflib.get_close_matches(str(name), list(keys), n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            known = ", ".join(keys)
            raise SweepError(
                f"unknown key '{name}'{hint}; known: {known}", field=f"{section}.{name}"
            )
    out: dict[str, tuple[Any, ...]] = {}
    for name, (check, default) in keys.items():
        if name not in data:
            if default is MISSING:
                raise SweepError("missing (required)", field=f"{section}.{name}")
            out[name] = (default,)
            continue
        out[name] = _axis_values(name, data[name], check, f"{section}.{name}")
    return out


def _mission_values(data: Any, kind: str) -> tuple[Any, ...]:
    from petriplan.sweep.missions import check_template

    raw = data.get("mission")
    if kind == "movingai":
        if raw is not None:
            raise SweepError(
                "movingai sweeps plan the scenario file's goals (anonymous); remove the mission",
                field="mission",
            )
        return ("goals",)
    if raw is None:
        raw = "visit-all"
    items = raw if isinstance(raw, list) else [raw]
    if not items:
        raise SweepError("an empty list of missions", field="mission")
    field = "mission" if not isinstance(raw, list) else "mission[{}]"
    return tuple(check_template(m, field.format(i)) for i, m in enumerate(items))


def _whole(data: Mapping[str, Any], name: str, default: int, lo: int) -> int:
    v = data.get(name, default)
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise _fail(f"expected a whole number >= {lo}", name, v)
    return v


def _refuse_mixed(values: Mapping[str, tuple[Any, ...]]) -> None:
    """Options that a collision mode of the sweep would ignore are refused (as ``petriplan
    plan`` refuses them)."""
    modes = values["collisions"]
    soft_only = [n for n in ("k", "k_max", "formulation") if any(v is not None for v in values[n])]
    if "hard" in modes and soft_only:
        raise SweepError(
            "applies to collisions: soft only (hard-collision plans are made of stages)",
            field=f"planner.{soft_only[0]}",
        )
    if "soft" in modes and any(v is not None for v in values["stages"]):
        raise SweepError("applies to collisions: hard only", field="planner.stages")


def parse_sweep(data: Any, source: str) -> Sweep:
    """Check a parsed sweep document.

    Parameters
    ----------
    data : object
        The document (a mapping).
    source : str
        What to call it in messages.

    Returns
    -------
    Sweep

    Raises
    ------
    SweepError
        Naming ``source``, the field and what is wrong.
    """
    if not isinstance(data, dict):
        raise SweepError("a sweep file is a mapping (generator, mission, planner, ...)")
    for name in data:
        if name not in TOP_KEYS:
            near = difflib.get_close_matches(str(name), TOP_KEYS, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise SweepError(
                f"unknown key '{name}'{hint}; known: {', '.join(TOP_KEYS)}", field=name
            )
    gen = data.get("generator")
    if not isinstance(gen, dict) or "kind" not in gen:
        raise SweepError("expected a mapping with a 'kind' (random or movingai)", field="generator")
    kind = _choice(KINDS)(gen["kind"], "generator.kind")
    gen_keys = RANDOM_KEYS if kind == "random" else MOVINGAI_KEYS
    values = _section(gen, "generator", gen_keys, skip=("kind",))
    values["mission"] = _mission_values(data, kind)
    values.update(_section(data.get("planner"), "planner", _planner_keys(kind)))
    limits = _section(data.get("limits"), "limits", LIMIT_KEYS)
    values.update({LIMIT_COLUMNS[k]: v for k, v in limits.items()})
    if kind == "random":
        _refuse_mixed(values)
    elif "tswap" in values["method"] and ("highs" in values["solver"] or False in values["retime"]):
        field = "solver" if "highs" in values["solver"] else "retime"
        raise SweepError(
            "does not apply to method: tswap (no solver, no retiming)", field=f"planner.{field}"
        )
    repeat = _whole(data, "repeat", 1, 1)
    seed = _whole(data, "seed", 0, 0)
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str):
        raise _fail("expected a text", "name", name)
    axes = tuple(n for n, v in values.items() if len(v) > 1)
    sweep = Sweep(source, name, kind, values, axes, repeat, seed)
    if sweep.n_runs > MAX_RUNS:
        raise SweepError(f"{sweep.n_runs} runs: more than {MAX_RUNS} (fewer values or repeats)")
    return sweep


def load_sweep(path: str | os.PathLike[str]) -> Sweep:
    """Read and check a sweep file (YAML, or JSON for ``.json``).

    Raises
    ------
    SweepError
        Naming the file, the field (and its line, in YAML) and what is wrong.
    """
    data, lines = read_document(path, error=SweepError)
    try:
        return parse_sweep(data, str(path))
    except InputError as exc:
        raise _located(exc, str(path), lines) from None


def _located(exc: InputError, source: str, lines: Lines) -> SweepError:
    field = exc.field or ""
    line = lines.get(field) if field else None
    return SweepError(exc.message, source=source, field=exc.field, line=line)
