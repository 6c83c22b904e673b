"""Typed plan statistics and the one writer of a plan file's ``stats`` (io.plan_json)."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from petriplan.errors import InternalError
from petriplan.io.plan_json import stats_document
from petriplan.planners.boolean import BooleanStats, HardStats, plan_boolean, plan_boolean_hard
from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    NetSize,
    PlanMetrics,
    PlanStats,
    flat,
    renamed,
)
from petriplan.solve import MilpSize, MilpStatus
from petriplan.spec.boolean import parse


def test_blocks_are_flattened_none_left_out_and_keys_renamed():
    @dataclass(frozen=True)
    class Inner:
        depth: int
        note: str | None = None

    @dataclass(frozen=True, kw_only=True)
    class Stats(PlanStats):
        lam: float | None = renamed("lambda")
        inner: Inner | None = None
        flat_inner: Inner | None = flat()

    stats = Stats(
        net=NetSize(4, 6, 2),
        metrics=PlanMetrics(objective=3.5, moves=2),
        lam=1.0,
        inner=Inner(1),
        flat_inner=Inner(2, "x"),
    )
    assert stats_document(stats) == {
        "places": 4,
        "transitions": 6,
        "robots": 2,
        "objective": 3.5,
        "moves": 2,
        "lambda": 1.0,
        "inner": {"depth": 1},
        "depth": 2,
        "note": "x",
    }
    assert stats_document(PlanStats()) == {}


def test_two_fields_writing_one_key_are_an_internal_error():
    @dataclass(frozen=True, kw_only=True)
    class Clash(PlanStats):
        moves: int | None = None

    with pytest.raises(InternalError, match="'moves'"):
        stats_document(Clash(metrics=PlanMetrics(moves=1), moves=2))


def test_attempts_are_written_with_their_label():
    attempts = (
        Attempt(0, AttemptStatus.of(MilpStatus.OPTIMAL), 0.5, 1.0, AttemptKind.RELAXATION),
        Attempt(0, AttemptStatus.WALKS, 0.0, 2.0, AttemptKind.GREEDY),
        Attempt(7, AttemptStatus.of(MilpStatus.INFEASIBLE), 0.25),
    )

    @dataclass(frozen=True, kw_only=True)
    class Searched(PlanStats):
        attempts: tuple[Attempt, ...] = ()

    assert stats_document(Searched(attempts=attempts))["attempts"] == [
        {"k": 0, "status": "relaxation-optimal", "seconds": 0.5, "objective": 1.0},
        {"k": 0, "status": "greedy-walks", "seconds": 0.0, "objective": 2.0},
        {"k": 7, "status": "infeasible", "seconds": 0.25, "objective": None},
    ]
    assert [a.label for a in attempts] == ["relaxation-optimal", "greedy-walks", "infeasible"]


def test_a_boolean_plan_keeps_typed_stats(seed_model):
    _, m = seed_model
    plan = plan_boolean(m, parse("final(Y1)", m.region_names))
    st = plan.stats
    assert isinstance(st, BooleanStats) and isinstance(st.milp, MilpSize)
    assert st.k == plan.k and st.metrics is not None
    assert st.metrics.objective == pytest.approx(plan.objective)
    doc = stats_document(st)
    assert doc["places"] == m.n_places and doc["variables"] == st.milp.variables
    assert doc["lambda"] == 1.0 and doc["mu"] == 1000.0
    assert doc["search"]["k_star"] >= doc["search"]["k_lower"] >= 0
    assert isinstance(doc["search"]["attempts"], list) and doc["search"]["attempts"]
    assert doc["search"]["relaxation"].keys() == doc.keys() & MilpSize.__dataclass_fields__.keys()


def test_a_hard_plan_keeps_typed_stats(seed_model):
    _, m = seed_model
    plan = plan_boolean_hard(m, parse("final(Y1)", m.region_names))
    st = plan.stats
    assert isinstance(st, HardStats) and st.metrics is not None
    assert st.metrics.makespan == plan.k and st.stages is not None
    doc = stats_document(st)
    assert doc["collisions"] == "hard" and doc["makespan"] == plan.k
    assert doc["search"]["stage_cap"] >= doc["stages"]
    assert "cnf" not in doc and "k" not in doc
