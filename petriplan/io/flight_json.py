"""Flight files (``petriplan-flight/1``), written atomically.

::

    {"format": "petriplan-flight/1", "dt": 0.01, "spec": "...", "verified": true,
     "drones": [{"t": [0.0, 0.01], "xyz": [[0.3, 2.2, 0.3], [0.3, 2.2, 0.31]],
                 "reference": [[...], ...], "stats": {"rms_error": 0.01, ...}}],
     "stats": {"rms_error": 0.02, "max_error": 0.06, "min_separation": 0.31, "duration": 14.2},
     "plan": {...the plan's statistics...}, "problems": []}

Times in seconds from the start of the mission (after the drones hover at their starts),
positions in metres, errors = distance between the flown and the reference position.
"""

from __future__ import annotations

from typing import Any

from petriplan.io.plan_json import jsonable, write_plan

__all__ = ["FORMAT", "flight_document", "write_flight"]

FORMAT = "petriplan-flight/1"


def _round(rows, digits: int = 4):
    return [[round(float(v), digits) for v in row] for row in rows]


def flight_document(result) -> dict[str, Any]:
    plan = result.mission.plan
    t = [round(float(v), 6) for v in result.t]
    drones = []
    for i in range(result.flown.shape[0]):
        drones.append(
            {
                "t": t,
                "xyz": _round(result.flown[i]),
                "reference": _round(result.reference[i]),
                "stats": result.drone_stats[i],
            }
        )
    doc = {
        "format": FORMAT,
        "dt": result.options.sample_period_s,
        "spec": result.mission.spec_text,
        "scenario": result.mission.scenario.name,
        "verified": bool(result.verdict.ok),
        "problems": list(result.verdict.problems),
        "drones": drones,
        "stats": result.stats,
        "plan": {
            "status": plan.status.value,
            **{k: v for k, v in plan.stats.items() if k != "search"},
        },
    }
    return jsonable(doc)


def write_flight(target: str, doc: dict[str, Any]) -> None:
    """Write atomically (``-``: standard output)."""
    write_plan(target, doc)
