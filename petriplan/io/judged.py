"""The documents ``petriplan verify`` judges: plan files, simulated flight files and CRTP mission
files, told apart by their ``format``."""

from __future__ import annotations

import os

from petriplan.errors import PlanFileError
from petriplan.io import flight_json, mission_json, plan_json
from petriplan.io.flight_json import FlightDocument, parse_flight
from petriplan.io.mission_json import CrtpMissionDocument, parse_mission
from petriplan.io.plan_json import PlanDocument, parse_plan, read_json_document

__all__ = ["FORMATS", "JudgedDocument", "read_judged"]

JudgedDocument = PlanDocument | FlightDocument | CrtpMissionDocument

#: the formats :func:`read_judged` reads
FORMATS = (plan_json.FORMAT, flight_json.FORMAT, mission_json.FORMAT)


def read_judged(path: str | os.PathLike[str]) -> JudgedDocument:
    """Read and validate a plan, flight or CRTP mission file, whichever its ``format`` says.

    Raises
    ------
    PlanFileError
        Naming the file and the bad field (``format`` when it is none of :data:`FORMATS`).
    """
    source = str(path)
    data = read_json_document(path)
    fmt = data.get("format")
    if fmt == flight_json.FORMAT:
        return parse_flight(data, source)
    if fmt == mission_json.FORMAT:
        return parse_mission(data, source)
    if fmt != plan_json.FORMAT:
        raise PlanFileError(
            f"expected format {', '.join(repr(f) for f in FORMATS[:-1])} or {FORMATS[-1]!r}, "
            f"found {fmt!r}",
            source=source,
            field="format",
        )
    return parse_plan(data, source)
