"""Reading a scenario document: the top level, then the 2D or the 3D form.

A workspace of six numbers ``[xmin, ymin, zmin, xmax, ymax, zmax]`` makes a 3D scenario
(:mod:`~petriplan.scenario.spatial`); a box of four numbers or a polygon makes a 2D one
(:mod:`~petriplan.scenario.planar`).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from petriplan.errors import ScenarioError
from petriplan.files.documents import Lines, read_document
from petriplan.scenario.common import TOP_KEYS, Checker, describe, is_flat_numbers
from petriplan.scenario.planar import Scenario, planar_scenario_from_dict
from petriplan.scenario.spatial import Scenario3D, scenario3d_from_dict

__all__ = ["AnyScenario", "load_scenario", "scenario_from_dict"]

#: a scenario of either form
AnyScenario = Scenario | Scenario3D


def load_scenario(path: str | os.PathLike[str]) -> Scenario | Scenario3D:
    """Load and validate a scenario file (``.yaml``, ``.yml`` or ``.json``).

    The file is read by the bounded reader :func:`petriplan.files.documents.read_document`
    (size, depth, aliases, duplicate keys) and checked by :func:`scenario_from_dict`.

    Parameters
    ----------
    path
        The scenario file; its stem is the scenario's name unless the file gives one.

    Returns
    -------
    Scenario or Scenario3D
        A 3D scenario when the workspace has six numbers, else a 2D one.

    Raises
    ------
    ScenarioError
        For a file that cannot be read or a field that is wrong (with its line in YAML).
    """
    data, lines = read_document(path, error=ScenarioError)
    return scenario_from_dict(data, source=str(path), lines=lines, default_name=Path(path).stem)


def scenario_from_dict(
    data: Any,
    *,
    source: str = "<scenario>",
    default_name: str = "scenario",
    lines: Lines | None = None,
) -> Scenario | Scenario3D:
    """Validate a parsed scenario document and build its scenario.

    Parameters
    ----------
    data
        The parsed document (a mapping of the keys in :data:`~petriplan.scenario.common.TOP_KEYS`,
        plus ``margin`` in 3D).
    source
        The file name that messages give.
    default_name
        The name when the document has no ``name``.
    lines
        The line of every field (YAML), for messages.

    Returns
    -------
    Scenario or Scenario3D
        A 3D scenario when the workspace has six numbers, else a 2D one.

    Raises
    ------
    ScenarioError
        For the first field that is wrong.
    """
    chk = Checker(source, lines or Lines())
    if not isinstance(data, Mapping):
        raise ScenarioError(
            f"the top level must be a mapping of keys ({', '.join(TOP_KEYS)}), "
            f"found {describe(data)}",
            source=source,
        )
    for required in ("workspace", "robots"):
        if required not in data:
            raise ScenarioError(f"missing required key '{required}'", source=source, field=required)
    name = data.get("name", default_name)
    if not isinstance(name, str) or not name.strip():
        raise chk.error("name", f"expected a non-empty text, found {describe(name)}")
    if is_flat_numbers(data["workspace"], 6):
        return scenario3d_from_dict(data, chk, name)
    return planar_scenario_from_dict(data, chk, name)
