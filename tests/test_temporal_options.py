"""The temporal planners' options: unknown choices are input errors, library messages name
options (the command line shows them as flags), and the command line passes only the options
the user gave (the defaults are the library's)."""

from __future__ import annotations

from pathlib import Path

import pytest

from petriplan.cli.flags import error_text, flag_wording
from petriplan.errors import InputError
from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.result import PlanStatus
from petriplan.planners.temporal.options import LtlPetriOptions
from petriplan.planners.temporal.petri import plan_ltl_petri
from petriplan.planners.temporal.product import ProductOptions
from petriplan.scenario import scenario_from_dict
from petriplan.spec.regex import parse_regex, regex_automaton

GRID = {
    "name": "grid",
    "workspace": [0, 0, 5, 3],
    "decomposition": {"method": "rectangular", "cell_size": 1},
    "regions": {"A": {"box": [4, 2, 5, 3]}, "B": {"box": [4, 0, 5, 1]}},
    "robots": [[0.5, 0.5]],
}


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"collisions": "harder"}, "collisions"),
        ({"method": "fast"}, "method"),
        ({"suffix": "sometimes"}, "suffix"),
        ({"k": 0}, "k"),
        ({"mu": -1.0}, "mu"),
    ],
)
def test_petri_options_refuse_unknown_values(options, field):
    with pytest.raises(InputError) as info:
        LtlPetriOptions(**options)
    assert info.value.field == field


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"collisions": "hard"}, "collisions"),  # the product says "avoid"
        ({"lasso": "yes"}, "lasso"),
        ({"lasso": 1}, "lasso"),
        ({"symmetric": "no"}, None),
        ({"max_states": 0}, "max_states"),
    ],
)
def test_product_options_refuse_unknown_values(options, field):
    with pytest.raises(InputError) as info:
        ProductOptions(**options)
    assert info.value.field == field


def test_the_composed_planner_names_options_the_cli_shows_as_flags():
    sc = scenario_from_dict(GRID)
    model = team_model(decompose(sc), sc.robots)
    aut = regex_automaton(parse_regex(".* ; B ; .* ; A", sc.region_names))
    plan = plan_ltl_petri(model, aut, LtlPetriOptions(method="composed", k=1))
    assert plan.status == PlanStatus.INFEASIBLE
    assert "(raise `k_max`, or decide it exactly with `planner` product)" in plan.message
    assert "raise --k-max, or decide it exactly with --planner product" in flag_wording(
        plan.message
    )


def test_plan_temporal_errors_name_options(seed_scenario, tmp_path):
    from petriplan.pipeline.temporal import plan_temporal

    cases = [
        (
            {"regex": "Y1", "ltl": "F Y1"},
            "mission",
            "give exactly one of --ltl, --regex and --buchi",
        ),
        ({"regex": "Y1", "collisions": "x"}, "collisions", "field '--collisions'"),
        ({"regex": "Y1", "planner": "product", "k_max": 3}, "k", "--k and --k-max apply"),
        ({"regex": "Y1", "planner": "product", "method": "stages"}, "method", "--method"),
        ({"buchi": " "}, "buchi", "field '--buchi': give the path of a HOA file"),
        ({"buchi": "/nonexistent/m.hoa"}, "buchi", "field '--buchi': file not found"),
    ]
    for kwargs, field, shown in cases:
        with pytest.raises(InputError) as info:
            plan_temporal(seed_scenario, **kwargs)
        assert info.value.field == field, kwargs
        assert "--" not in str(info.value), kwargs
        assert shown in error_text(info.value), (kwargs, error_text(info.value))


def test_parse_mission_refuses_an_automaton_for_a_text_kind(seed_scenario):
    from petriplan.pipeline.temporal import parse_mission

    aut = regex_automaton(parse_regex(".* ; Y1", seed_scenario.region_names))
    with pytest.raises(InputError, match="is text"):
        parse_mission(seed_scenario, aut, "regex")


SEED = str(Path(__file__).resolve().parent.parent / "examples" / "seed.yaml")


def test_the_command_line_passes_only_the_options_given(monkeypatch):
    """No library default is repeated by the command line: what the user did not give reaches
    plan_temporal as None (the planners' options then hold the defaults)."""
    import petriplan.pipeline.temporal as temporal
    from petriplan.cli import main

    seen = {}

    def fake(scenario, **kwargs):
        seen.update(kwargs)
        raise InputError("stop here")

    monkeypatch.setattr(temporal, "plan_temporal", fake)
    assert main(["plan", SEED, "--regex", ".* ; Y1", "-q"]) == 2
    assert seen["lam"] is None and seen["mu"] is None and seen["collisions"] is None
    assert "planner" not in seen and seen["time_limit_s"] is None
    seen.clear()
    assert main(["plan", SEED, "--regex", ".* ; Y1", "--mu", "5", "-q"]) == 2
    assert seen["mu"] == 5.0 and seen["lam"] is None
