"""What 2D and 3D scenarios share about the team: robot names, robot types and low obstacles.

A scenario's ``robots`` is a list of start points (robots ``r0, r1, ...`` of the default type
``robot``) or of entries ``{name: r1, at: [x, y], type: ground}`` (both keys but ``at``
optional), mixed freely.  ``types`` declares the types besides ``robot``::

    types:
      ground: {radius: 0.2, speed: 1.0, avoid: [Water]}   # every key optional
      drone: {}

A type's ``radius`` defaults to the scenario's ``robot_radius``, its ``speed`` to the plan's;
``avoid`` names regions its robots never enter.  An obstacle ``{polygon: [...], blocks:
[ground]}`` (or ``{box: [...], blocks: [...]}``) blocks only the types it names: a *low
obstacle* (:class:`LowObstacle`) that the other types pass over.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from petriplan.errors import InternalError
from petriplan.scenario.common import Checker, RobotType, describe
from petriplan.spec.boolean import KEYWORDS, NAME_PATTERN

__all__ = [
    "DEFAULT_TYPE",
    "LowObstacle",
    "RESERVED_NAMES",
    "ROBOT_KEYS",
    "TYPE_KEYS",
    "Team",
    "ZONE_PREFIX",
    "check_team",
    "default_types",
    "normalise_team",
    "parse_blocks",
    "parse_robots",
    "parse_types",
    "split_blocks",
]

#: the type of a robot whose entry names none; always declared
DEFAULT_TYPE = "robot"
#: the keys of a type's entry under ``types``
TYPE_KEYS = ("radius", "speed", "avoid", "decks")
#: the form of a deck name (the firmware's ``deck.<name>`` parameters)
DECK_NAME = re.compile(r"bc[A-Za-z0-9]+")
#: the keys of a robot's entry under ``robots``
ROBOT_KEYS = ("name", "at", "type")
#: the prefix of the hidden regions :meth:`zone_regions` gives (``~`` keeps them out of missions)
ZONE_PREFIX = "~zone:"
#: words of the mission language that no robot or type may be called
RESERVED_NAMES = KEYWORDS | {"count"}


@dataclass(frozen=True)
class LowObstacle:
    """An obstacle that blocks some types only (the others pass over it).

    Parameters
    ----------
    polygon
        Its shape (2D).
    blocks
        The names of the types it blocks.
    """

    polygon: Any
    blocks: frozenset[str]


class Team(NamedTuple):
    """The team as a scenario file gives it: starts ``(N, dim)``, names and types."""

    starts: np.ndarray
    names: tuple[str, ...]
    types: tuple[str, ...]
    explicit: tuple[bool, ...]  # was the name given (not a default r<i>)?


def default_types() -> dict[str, RobotType]:
    """The types of a scenario that declares none: the default type only."""
    return {DEFAULT_TYPE: RobotType(DEFAULT_TYPE)}


def normalise_team(
    n: int,
    names: tuple[str, ...],
    types: tuple[str, ...],
    type_map: Mapping[str, RobotType] | None,
) -> tuple[tuple[str, ...], tuple[str, ...], dict[str, RobotType]]:
    """The team fields of a scenario of ``n`` robots with the defaults filled in: names
    ``r0..``, type ``robot``, the default type declared.  A team whose names are the defaults
    follows ``n`` (a scenario copied with other starts); any other mismatch is an error.

    Raises
    ------
    InternalError
        For names or types that do not match the robots, or an undeclared type.
    """
    tmap = dict(type_map) if type_map else {}
    tmap.setdefault(DEFAULT_TYPE, RobotType(DEFAULT_TYPE))
    defaults = tuple(f"r{i}" for i in range(len(names)))
    if len(names) != n and names == defaults and set(types) <= {DEFAULT_TYPE}:
        names, types = (), ()
    if not names:
        names = tuple(f"r{i}" for i in range(n))
    if not types:
        types = (DEFAULT_TYPE,) * n
    if len(names) != n or len(types) != n:
        raise InternalError(f"a team of {n} robots with {len(names)} names and {len(types)} types")
    for t in types:
        if t not in tmap:
            raise InternalError(f"robot type {t!r} is not declared")
    return tuple(names), tuple(types), tmap


def _name_ok(name: Any) -> bool:
    return isinstance(name, str) and bool(NAME_PATTERN.match(name)) and name not in RESERVED_NAMES


def _name_rule(what: str, name: Any) -> str:
    reserved = ", ".join(f"'{k}'" for k in sorted(RESERVED_NAMES))
    return (
        f"invalid {what} name {name!r}: use letters, digits and '_', not starting with a "
        f"digit, and none of {reserved}"
    )


def parse_types(chk: Checker, raw: Any, region_names: Sequence[str]) -> dict[str, RobotType]:
    """The ``types`` mapping (the default type ``robot`` added when not declared).

    Raises
    ------
    ScenarioError
        For a bad name, an unknown key, a negative radius, a speed that is not positive or an
        unknown region in ``avoid``.
    """
    types = default_types()
    if raw is None:
        return types
    if not isinstance(raw, Mapping):
        raise chk.error(
            "types", f"expected a mapping of type names to their settings, found {describe(raw)}"
        )
    for key, value in raw.items():
        if not _name_ok(key):
            raise chk.error(f"types.{key}", _name_rule("type", key))
        fld = f"types.{key}"
        if value is None:
            value = {}
        if not isinstance(value, Mapping):
            raise chk.error(
                fld, f"expected a mapping of {', '.join(TYPE_KEYS)}, found {describe(value)}"
            )
        chk.keys(value, TYPE_KEYS, fld)
        radius = None
        if "radius" in value:
            radius = chk.number(value["radius"], f"{fld}.radius")
            if radius < 0:
                raise chk.error(f"{fld}.radius", f"must be >= 0, found {radius:g}")
        speed = None
        if "speed" in value:
            speed = chk.number(value["speed"], f"{fld}.speed")
            if speed <= 0:
                raise chk.error(f"{fld}.speed", f"must be positive, found {speed:g}")
        avoid = _avoid(chk, value.get("avoid", []), f"{fld}.avoid", region_names)
        decks = _decks(chk, value.get("decks", []), f"{fld}.decks")
        types[key] = RobotType(key, radius, speed, avoid, decks)
    return types


def _decks(chk: Checker, raw: Any, fld: str) -> tuple[str, ...]:
    """Deck names as the firmware's ``deck.<name>`` parameters spell them (``bc`` then letters
    and digits); which ones a simulated Crazyflie knows is checked where drones are served."""
    if not isinstance(raw, list | tuple):
        raise chk.error(fld, f"expected a list of deck names (bcFlow2...), found {describe(raw)}")
    out: list[str] = []
    for j, name in enumerate(raw):
        if not isinstance(name, str) or not DECK_NAME.fullmatch(name):
            shown = repr(name) if isinstance(name, str) else describe(name)
            raise chk.error(
                f"{fld}[{j}]", f"not a deck name {shown}: expected bc then letters, e.g. bcFlow2"
            )
        if name not in out:
            out.append(name)
    return tuple(out)


def _avoid(chk: Checker, raw: Any, fld: str, region_names: Sequence[str]) -> tuple[str, ...]:
    if not isinstance(raw, list | tuple):
        raise chk.error(fld, f"expected a list of region names, found {describe(raw)}")
    known = ", ".join(region_names) or "none"
    out: list[str] = []
    for j, rname in enumerate(raw):
        if not isinstance(rname, str) or rname not in region_names:
            shown = repr(rname) if isinstance(rname, str) else describe(rname)
            raise chk.error(f"{fld}[{j}]", f"unknown region {shown} (known regions: {known})")
        if rname not in out:
            out.append(rname)
    return tuple(out)


def parse_robots(chk: Checker, raw: Any, dim: int) -> Team:
    """The ``robots`` list: points, or entries ``{name, at, type}``, or both mixed.  Names and
    types are checked for form here and against the scenario by :func:`check_team`.

    Raises
    ------
    ScenarioError
        For an empty team, a malformed point or entry, or a bad name.
    """
    point = "[x, y]" if dim == 2 else "[x, y, z]"
    if not isinstance(raw, list | tuple):
        raise chk.error("robots", f"expected a list of start points {point}, found {describe(raw)}")
    if len(raw) == 0:
        what = "robot start" if dim == 2 else "start"  # the words of earlier versions
        raise chk.error("robots", f"the team is empty: give at least one {what} {point}")
    starts, names, types, explicit = [], [], [], []
    for i, entry in enumerate(raw):
        fld = f"robots[{i}]"
        name, rtype = f"r{i}", DEFAULT_TYPE
        if isinstance(entry, Mapping):
            chk.keys(entry, ROBOT_KEYS, fld)
            if "at" not in entry:
                raise chk.error(fld, f"missing key 'at' (the start {point})")
            if "name" in entry:
                name = entry["name"]
                if not _name_ok(name):
                    raise chk.error(f"{fld}.name", _name_rule("robot", name))
            if "type" in entry:
                rtype = entry["type"]
                if not _name_ok(rtype):
                    raise chk.error(f"{fld}.type", _name_rule("type", rtype))
            starts.append(chk.point(entry["at"], f"{fld}.at", dim=dim))
        else:
            starts.append(chk.point(entry, fld, dim=dim))
        names.append(name)
        types.append(rtype)
        explicit.append(isinstance(entry, Mapping) and "name" in entry)
    return Team(np.array(starts, dtype=float), tuple(names), tuple(types), tuple(explicit))


def check_team(
    chk: Checker, team: Team, types: Mapping[str, RobotType], region_names: Sequence[str]
) -> None:
    """Names unique and unambiguous in missions, every robot's type declared.

    A name given in the file may be neither a type's name nor a region's; a default name
    ``r<i>`` that equals a region's name is kept (old scenarios load as before).

    Raises
    ------
    ScenarioError
        At ``robots[i].name`` or ``robots[i].type``.
    """
    seen: dict[str, int] = {}
    for i, (name, rtype, given) in enumerate(
        zip(team.names, team.types, team.explicit, strict=True)
    ):
        fld = f"robots[{i}].name" if given else f"robots[{i}]"
        if name in seen:
            raise chk.error(
                fld, f"robot name {name} is used twice (robots[{seen[name]}] and robots[{i}])"
            )
        seen[name] = i
        if name in types:
            raise chk.error(
                fld, f"robot name {name} is also a type's name: a mission could not tell them apart"
            )
        if given and name in region_names:
            raise chk.error(
                fld,
                f"robot name {name} is also a region's name: a mission could not tell them apart",
            )
        if rtype not in types:
            declared = ", ".join(types)
            raise chk.error(
                f"robots[{i}].type",
                f"unknown type {rtype!r} (declared types: {declared}); declare it under `types`",
            )


def split_blocks(chk: Checker, value: Any, fld: str) -> tuple[Any, Any]:
    """(the shape of an obstacle entry, its raw ``blocks`` list or None)."""
    if isinstance(value, Mapping) and "blocks" in value:
        shape = {k: v for k, v in value.items() if k != "blocks"}
        if not shape:
            raise chk.error(fld, "an obstacle with `blocks` needs a 'polygon' or a 'box' too")
        return shape, value["blocks"]
    return value, None


def parse_blocks(
    chk: Checker, raw: Any, fld: str, types: Mapping[str, RobotType]
) -> frozenset[str] | None:
    """The types an obstacle blocks, or None when it blocks every declared type.

    Raises
    ------
    ScenarioError
        For a list that is empty or names an undeclared type.
    """
    if not isinstance(raw, list | tuple):
        raise chk.error(fld, f"expected a list of type names, found {describe(raw)}")
    if not raw:
        raise chk.error(
            fld, "an empty `blocks` blocks no robot: name the types it blocks, or drop the obstacle"
        )
    declared = ", ".join(types)
    for j, t in enumerate(raw):
        if not isinstance(t, str) or t not in types:
            shown = repr(t) if isinstance(t, str) else describe(t)
            raise chk.error(f"{fld}[{j}]", f"unknown type {shown} (declared types: {declared})")
    blocks = frozenset(raw)
    return None if blocks >= set(types) else blocks
