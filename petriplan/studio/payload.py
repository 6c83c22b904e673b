"""A plan or a flight as the browser draws it: the plan file plus what the file leaves out
(the cells' shapes, the verifier's reasons, the summary the command line prints)."""

from __future__ import annotations

from collections import defaultdict
from typing import Any

import numpy as np

__all__ = ["conflicts_of", "flight_payload", "plan_payload"]

#: a flown trajectory is sent at most this many samples a second
FLOWN_HZ = 20.0


def _cells(decomposition: Any) -> list[dict[str, Any]]:
    """Every cell's outline (2D polygon, or a prism's footprint and z range) and labels."""
    names = list(decomposition.region_names)
    labels = np.asarray(decomposition.labels, dtype=bool)
    out = []
    for i, cell in enumerate(decomposition.cells):
        shape = getattr(cell, "footprint", cell)
        z = [float(cell.zmin), float(cell.zmax)] if hasattr(cell, "footprint") else None
        ring = [[round(float(x), 9), round(float(y), 9)] for x, y in shape.exterior.coords[:-1]]
        cell_labels = [names[j] for j in np.flatnonzero(labels[i])] if labels.size else []
        out.append({"id": i, "polygon": ring, "labels": cell_labels, "z": z})
    return out


def conflicts_of(robots: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The steps at which two or more robots of a plan file occupy the same cell."""
    shared: dict[tuple[int, int], list[int]] = defaultdict(list)
    for r, robot in enumerate(robots):
        for step, cell in enumerate(robot.get("cells") or []):
            shared[(step, int(cell))].append(r)
    return [
        {"step": step, "cell": cell, "robots": who}
        for (step, cell), who in sorted(shared.items())
        if len(who) > 1
    ]


def _verdict(verdict: Any) -> dict[str, Any] | None:
    if verdict is None:
        return None
    problems = getattr(verdict, "problems", None) or getattr(verdict, "reasons", None) or ()
    return {
        "ok": bool(getattr(verdict, "ok", False)),
        "summary": verdict.summary(),
        "problems": [str(p) for p in problems],
    }


def plan_payload(
    result: Any, document: dict[str, Any], summary: list[str], collisions: str
) -> dict[str, Any]:
    """A plan job's result (docs/studio.md): ``document`` is the plan file."""
    plan = result.plan
    return {
        "status": plan.status.value,
        "has_plan": bool(plan.status.has_plan),
        "message": plan.message,
        "summary": summary,
        "verdict": _verdict(result.verdict),
        "dim": int(result.scenario.dim),
        "cells": _cells(result.decomposition),
        "conflicts": conflicts_of(document.get("robots") or []),
        "collisions": collisions,
        "plan": document,
    }


def _decimated(t: np.ndarray, xyz: np.ndarray) -> list[list[float]]:
    if len(t) < 2:
        keep = np.arange(len(t))
    else:
        step = max(1, int(round(1.0 / (FLOWN_HZ * float(np.median(np.diff(t)))))))
        keep = np.unique(np.concatenate((np.arange(0, len(t), step), [len(t) - 1])))
    return [[round(float(t[i]), 4), *(round(float(v), 5) for v in xyz[i])] for i in keep]


def flight_payload(result: Any, document: dict[str, Any], summary: list[str]) -> dict[str, Any]:
    """A fly job's result (docs/studio.md): ``document`` is the flight file."""
    mission = result.mission
    names = list(getattr(mission.scenario, "robot_names", ())) or [
        f"d{i}" for i in range(len(result.flown))
    ]
    drones = []
    for i, flown in enumerate(result.flown):
        ds = result.drone_stats[i]
        ref_t = np.asarray(result.t, dtype=float)
        drones.append(
            {
                "name": names[i] if i < len(names) else f"d{i}",
                "planned": _decimated(ref_t, np.asarray(result.reference[i], dtype=float)),
                "flown": _decimated(ref_t, np.asarray(flown, dtype=float)),
                "rms_error": float(ds.rms_error),
                "max_error": float(ds.max_error),
            }
        )
    st = result.stats
    return {
        "status": mission.plan.status.value,
        "has_plan": True,
        "message": mission.plan.message,
        "summary": summary,
        "verdict": _verdict(result.verdict),
        "dim": 3,
        "drones": drones,
        "stats": {
            "duration": float(st.duration),
            "rms_error": float(st.rms_error),
            "max_error": float(st.max_error),
            "min_separation": None if st.min_separation is None else float(st.min_separation),
            "min_obstacle_distance": None
            if st.min_obstacle_distance is None
            else float(st.min_obstacle_distance),
        },
        "flight": document,
    }
