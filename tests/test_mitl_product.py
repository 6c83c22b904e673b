"""The MITL baseline (the time-expanded product search, ``--planner product``) against the
MILP on the same grid: the same answers and the same optimal distance on its fragment."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from petriplan.cli import main
from petriplan.errors import InputError
from petriplan.pipeline.mitl import plan_mitl
from petriplan.scenario import load_scenario

STRIP = (Path(__file__).resolve().parent / "data" / "mitl_strip.yaml").read_text()
GRID = {"decomposition": "grid", "cell_size": 2.0}


@pytest.fixture
def strip(tmp_path):
    p = tmp_path / "strip.yaml"
    p.write_text(STRIP)
    return load_scenario(str(p)), p


FORMULAS = [
    "F[0,12] Goal",
    "F[0,12] Goal & G[0,30] !Y2",  # the detour through the top row
    "F[0,6] Goal",  # too soon: infeasible on the grid (the fastest arrival is 7 s)
    "F[0,20] (Goal & G[0,4] Goal) & F[0,20] Home",
    "G !Y2 & F Goal & F[0,3] !Home",
    "F[5,20] (Y2 | Goal)",
]


@pytest.mark.parametrize("formula", FORMULAS)
def test_the_product_search_agrees_with_the_milp(strip, formula):
    sc, _ = strip
    milp = plan_mitl(sc, formula, dt=1.0, **GRID)
    product = plan_mitl(sc, formula, dt=1.0, planner="product", **GRID)
    assert milp.plan.has_plan == product.plan.has_plan
    assert milp.plan.k == product.plan.k  # the same grid
    if not product.plan.has_plan:
        assert product.plan.status.value == "infeasible"
        return
    assert product.verdict is not None and product.verdict.ok
    d_milp = milp.plan.stats.metrics.distance
    d_product = product.plan.stats.metrics.distance
    assert d_product == pytest.approx(d_milp, abs=1e-9)


def test_the_product_refuses_what_it_cannot_plan(strip):
    sc, _ = strip
    with pytest.raises(InputError, match="product baseline plans conjunctions"):
        plan_mitl(sc, "G[0,20] F[0,10] Goal", dt=1.0, planner="product", **GRID)
    with pytest.raises(InputError, match="soft only"):
        plan_mitl(sc, "F[0,20] Goal", dt=1.0, planner="product", collisions="hard", **GRID)


def test_a_product_state_cap_is_a_limit(strip, capsys):
    _, path = strip
    args = ["plan", str(path), "--mitl", "F[0,30] Goal", "--planner", "product"]
    rc = main([*args, "--max-states", "50", "--decomposition", "grid", "--cell-size", "2"])
    assert rc == 4
    assert "50 states" in capsys.readouterr().out


def test_the_command_line_plans_and_verifies_with_the_product(strip, tmp_path, capsys):
    _, path = strip
    out = tmp_path / "plan.json"
    args = ["plan", str(path), "--mitl", "F[0,12] Goal", "--planner", "product", "--dt", "1"]
    assert main([*args, "--decomposition", "grid", "--cell-size", "2", "--out", str(out)]) == 0
    assert json.loads(out.read_text())["stats"]["solved_by"] == "product search"
    assert main(["verify", str(path), str(out)]) == 0
    assert main([*args, "--lambda", "2"]) == 2  # a MILP option
    assert "--lambda applies to the MITL MILP" in capsys.readouterr().err


def test_a_plan_entering_a_region_at_its_deadline_meets_it():
    """The baseline's plan on the seed enters Y1 exactly at 40 s, at an edge's midpoint: the
    verifier reads the crossing at that row's instant (it read 40.000000001 s, and the plan
    failed its own check)."""
    import dataclasses

    sc = load_scenario(str(Path(__file__).resolve().parent.parent / "examples" / "seed.yaml"))
    one = dataclasses.replace(sc, robots=sc.robots[:1])
    result = plan_mitl(one, "F[0,40] Y1 & G[0,60] !Y2", planner="product")
    assert result.verdict is not None and result.verdict.ok


def test_the_product_names_itself_in_its_statuses(strip):
    sc, _ = strip
    capped = plan_mitl(sc, "F[0,30] Goal", planner="product", max_states=50, **GRID)
    assert capped.plan.status.value == "limit"
    assert capped.plan.method == "mitl-grid-product"
    late = plan_mitl(sc, "F[0,3] Goal", planner="product", **GRID)
    assert late.plan.status.value == "infeasible" and late.plan.method == "mitl-grid-product"
