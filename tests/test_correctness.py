"""Issue 10's wrong answers in the decompositions and planners, each pinned by a test that failed
before its fix: a grid that disconnected its own cell graph, options accepted and ignored, a
relaxation's plan thrown away under a limit, "optimal" without saying with respect to what."""

from __future__ import annotations

import json
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
import shapely

from petriplan.cli import main
from petriplan.errors import InputError, InternalError
from petriplan.geometry import DEFAULT_MAX_CELLS, METHODS, decompose
from petriplan.geometry.connectivity import check_connected, free_components_2d
from petriplan.scenario import load_scenario
from petriplan.scenario.generate import random_scenario

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

# --------------------------------------------------------------------------------------------
# every decomposition is as connected as the free space

SIZES = {"grid": (None, 0.7, 1.1, 0.3, 0.25, 0.2), "rectangular": (None, 0.7, 1.1, 0.3)}


def _scenarios():
    out = [load_scenario(EXAMPLES / "seed.yaml"), load_scenario(EXAMPLES / "rmtool_grid.yaml")]
    out.append(load_scenario(EXAMPLES / "ltl_rmtool_exemplu1.yaml"))
    for seed in range(4):
        out.append(random_scenario(seed, n_obstacles=6, axis_aligned=seed % 2 == 0))
    return out


def _graph_parts(d) -> int:
    g = nx.Graph()
    g.add_nodes_from(range(d.n_cells))
    g.add_edges_from(map(tuple, d.edges.tolist()))
    return nx.number_connected_components(g)


def _free_parts(scenario) -> int:
    area_tol = 1e-14 * scenario.workspace.area
    return sum(1 for p in shapely.get_parts(scenario.free_space) if p.area > area_tol)


@pytest.mark.parametrize("index", range(7))
@pytest.mark.parametrize("method", METHODS)
def test_cell_graph_has_the_free_space_components(index, method):
    scenario = _scenarios()[index]
    for size in SIZES.get(method, (None,)):
        d = decompose(scenario, method, cell_size=size)
        assert _graph_parts(d) == _free_parts(scenario), (scenario.name, method, size)


def test_split_free_space_keeps_both_parts():
    from petriplan.scenario import scenario_from_dict

    sc = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 4],
            "obstacles": [{"box": [4.7, 0, 5.3, 4]}],
            "regions": {"A": {"box": [1, 1, 2, 2]}, "B": {"box": [8, 1, 9, 2]}},
            "robots": [[0.5, 0.5], [9.5, 3.5]],
        }
    )
    for method in METHODS:
        for size in SIZES.get(method, (None,)):
            d = decompose(sc, method, cell_size=size)
            assert _graph_parts(d) == 2 == _free_parts(sc)


def test_the_check_catches_a_missing_adjacency(seed_scenario):
    d = decompose(seed_scenario, "grid", cell_size=0.7)
    free = free_components_2d(seed_scenario.free_space, 1e-14 * seed_scenario.workspace.area)
    check_connected("grid", d.n_cells, d.edges, free)  # the real graph passes
    cell = int(d.edges[0, 0])
    cut = d.edges[(d.edges != cell).all(axis=1)]  # the cell loses every neighbour
    with pytest.raises(InternalError, match="connected part"):
        check_connected("grid", d.n_cells, cut, free)


@pytest.mark.parametrize("size", ["0.7", "1.1"])
def test_seed_on_a_grid_is_feasible(tmp_path, size, capsys):
    out = tmp_path / "p.json"
    rc = main(
        ["plan", str(EXAMPLES / "seed.yaml"), "--decomposition", "grid", "--cell-size", size]
        + ["--out", str(out), "-q"]
    )
    assert rc == 0, capsys.readouterr().err
    assert json.loads(out.read_text())["verified"] is True


def test_route_on_a_fine_grid_reaches_the_goal(tmp_path, capsys):
    rc = main(
        ["route", str(EXAMPLES / "seed.yaml"), "--decomposition", "grid", "--cell-size", "0.2"]
        + ["--from", "1", "1", "--to", "17", "8", "--out", str(tmp_path / "r.json")]
    )
    assert rc == 0, capsys.readouterr().err


# --------------------------------------------------------------------------------------------
# resource guard and cell sizes where they do nothing


@pytest.mark.parametrize("method", ["grid", "rectangular"])
@pytest.mark.parametrize("size", ["1e-9", "0.005"])
def test_too_many_cells_is_refused_before_the_work(method, size, capsys, tmp_path):
    out = tmp_path / "p.json"
    rc = main(
        ["plan", str(EXAMPLES / "seed.yaml"), "--decomposition", method, "--cell-size", size]
        + ["--out", str(out)]
    )
    err = capsys.readouterr().err
    assert rc == 2 and "--max-cells" in err and f"{DEFAULT_MAX_CELLS:,}" in err
    assert not out.exists()


def test_max_cells_can_be_lowered_and_raised(seed_scenario):
    with pytest.raises(InputError, match="limit is 100"):
        decompose(seed_scenario, "grid", cell_size=0.5, max_cells=100)
    d = decompose(seed_scenario, "grid", cell_size=0.5, max_cells=2_000)
    assert 100 < d.n_cells <= 2_000


@pytest.mark.parametrize("method", ["triangular", "trapezoidal", "polytopal"])
def test_cell_size_is_refused_where_it_does_nothing(method, capsys):
    rc = main(["plan", str(EXAMPLES / "seed.yaml"), "--decomposition", method, "--cell-size", "1"])
    assert rc == 2 and "takes no cell size" in capsys.readouterr().err


# --------------------------------------------------------------------------------------------
# options honoured or refused


def test_k_max_caps_the_horizon(tmp_path, capsys):
    out = tmp_path / "p.json"
    rc = main(["plan", str(EXAMPLES / "seed.yaml"), "--k-max", "12", "--out", str(out), "-q"])
    assert rc == 0, capsys.readouterr().err
    doc = json.loads(out.read_text())
    assert doc["stats"]["k"] <= 12
    assert all(len(r["cells"]) <= 13 for r in doc["robots"])
    # below the fewest steps the mission needs, the cap gives "infeasible", never a longer plan
    rc = main(["plan", str(EXAMPLES / "seed.yaml"), "--k-max", "6", "--out", str(out), "-q"])
    doc = json.loads(out.read_text())
    assert rc == 3 and doc["robots"] == [] and "k_max = 6" in doc["message"]


def test_fixed_stages_are_kept(tmp_path, capsys):
    out = tmp_path / "p.json"
    rc = main(
        ["plan", str(EXAMPLES / "seed.yaml"), "--collisions", "hard", "--stages", "3"]
        + ["--out", str(out), "-q"]
    )
    assert rc == 0, capsys.readouterr().err
    st = json.loads(out.read_text())["stats"]
    assert st["stages"] == 3 and st["stages_minimal"] is False
    rc = main(["plan", str(EXAMPLES / "seed.yaml"), "--collisions", "hard", "--out", str(out)])
    st = json.loads(out.read_text())["stats"]
    assert rc == 0 and st["stages"] == 2 and st["stages_minimal"] is True


@pytest.mark.parametrize(
    "extra",
    [
        ["--collisions", "hard", "--k", "5"],
        ["--collisions", "hard", "--k-max", "5"],
        ["--collisions", "hard", "--lambda", "2"],
        ["--collisions", "hard", "--mu", "0"],
        ["--collisions", "hard", "--formulation", "seed"],
        ["--stages", "2"],
        ["--solver", "scipy", "--threads", "2"],
        ["--regex", ".* ; Y1", "--formulation", "entries"],
        ["--regex", ".* ; Y1", "--smooth", "euclid"],
        ["--regex", ".* ; Y1", "--planner", "product", "--lambda", "2"],
        ["--regex", ".* ; Y1", "--planner", "product", "--mip-gap", "0.1"],
        ["--plot", "-"],
        ["--max-states", "10"],
        ["--regex", ".* ; Y1", "--max-states", "10"],
        ["--regex", ".* ; Y1", "--planner", "product", "--max-variables", "10"],
    ],
)
def test_ignored_options_are_refused(extra, capsys):
    rc = main(["plan", str(EXAMPLES / "seed.yaml"), *extra])
    err = capsys.readouterr().err
    assert rc == 2, err
    flag = next(a for a in extra if a.startswith("--") and a not in ("--collisions", "--regex"))
    if flag == "--planner":
        flag = extra[-2]
    assert flag in err


def test_default_weights_still_apply(tmp_path, capsys):
    """The defaults filled in by the command line are the library's: same plan either way."""
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert main(["plan", str(EXAMPLES / "seed.yaml"), "--out", str(a), "-q"]) == 0
    assert (
        main(
            ["plan", str(EXAMPLES / "seed.yaml"), "--lambda", "1", "--mu", "1000"]
            + ["--formulation", "crossings", "--out", str(b), "-q"]
        )
        == 0
    )
    da, db = json.loads(a.read_text()), json.loads(b.read_text())
    assert da["stats"]["objective"] == pytest.approx(db["stats"]["objective"])
    assert [r["cells"] for r in da["robots"]] == [r["cells"] for r in db["robots"]]


# --------------------------------------------------------------------------------------------
# the relaxation's walks kept (with detours) instead of "limit: no plan"


def test_faked_visits_are_repaired_with_detours(seed_model):
    from petriplan.planners.boolean.relax import detour_plan
    from petriplan.spec.boolean import evaluate, parse

    d, model = seed_model
    names = list(model.region_names)
    spec = parse("Y1 & Y3 & !Y2", names)
    starts = [[int(p)] for p in model.robot_places]  # every robot idle: the visits are missing
    forbidden = np.flatnonzero(model.V.toarray()[names.index("Y2")] > 0)
    plan = detour_plan(model, spec, starts, [names.index("Y1"), names.index("Y3")], forbidden, None)
    assert plan is not None
    runs, markings, firings = plan
    assert (runs[:, -1] == model.robot_places).all()  # detours come back: no end changes
    V = model.V.toarray().astype(bool)
    visited = {names[g] for g in np.flatnonzero(V @ markings.sum(axis=0) > 0)}
    ended = {names[g] for g in np.flatnonzero(V @ markings[-1] > 0)}
    assert evaluate(spec, visited, ended) and "Y2" not in visited
    # consecutive cells of every run are one move apart, and the firings replay the markings
    for run in runs:
        for a, b in zip(run[:-1], run[1:], strict=True):
            assert a == b or model.transition(int(a), int(b)) >= 0
    C = (model.post - model.pre).toarray()
    for i in range(firings.shape[0]):
        assert (markings[i + 1] == markings[i] + C @ firings[i]).all()


def test_detours_never_enter_forbidden_cells(seed_model):
    from petriplan.planners.boolean.relax import detour_plan
    from petriplan.spec.boolean import parse

    d, model = seed_model
    names = list(model.region_names)
    # Y1 is only reachable by crossing nothing forbidden if the forbidden set leaves a way:
    # forbid every cell but the starts' and Y1's neighbours is too strong: no plan, None
    allowed = set(int(p) for p in model.robot_places)
    forbidden = np.array([p for p in range(model.n_places) if p not in allowed])
    spec = parse("Y1", names)
    starts = [[int(p)] for p in model.robot_places]
    assert detour_plan(model, spec, starts, [names.index("Y1")], forbidden, None) is None


# --------------------------------------------------------------------------------------------
# "optimal" says with respect to what


def test_hops_route_is_not_called_optimal(tmp_path, capsys):
    out = tmp_path / "r.json"
    rc = main(
        ["route", str(EXAMPLES / "seed.yaml"), "--from", "1", "1", "--to", "17", "8"]
        + ["--cost", "hops", "--out", str(out)]
    )
    assert rc == 0
    doc = json.loads(out.read_text())
    assert doc["status"] == "feasible"
    assert "number of cells" in doc["message"] and "not proven the shortest" in doc["message"]


def test_horizon_optimal_plan_says_so(seed_scenario):
    """Without the horizon-free bound (its budget too small to solve it), a plan optimal at its
    k says it is the best of k steps, not the best plan."""
    from petriplan.pipeline import plan_mission
    from petriplan.planners.boolean import BooleanOptions

    opts = BooleanOptions(k=10, relaxation_budget_s=1e-4)
    plan = plan_mission(seed_scenario, None, options=opts).plan
    assert plan.status.value == "optimal" and not plan.stats.search.optimal_for_every_k
    assert "the best plan of 10 steps" in plan.message
    assert "not proven unable to do better" in plan.message


# --------------------------------------------------------------------------------------------
# the summary of large teams


def test_large_team_summary_is_one_line(tmp_path, capsys):
    from petriplan.scenario import scenario_from_dict

    robots = [[0.5 + 0.8 * (i % 10), 0.5 + 0.8 * (i // 10)] for i in range(30)]
    doc = {
        "workspace": [0, 0, 10, 10],
        "regions": {"A": {"box": [8, 8, 10, 10]}},
        "robots": robots,
        "spec": "final(A)",
    }
    path = tmp_path / "team.json"
    path.write_text(json.dumps(doc))
    scenario_from_dict(doc)  # valid
    rc = main(["plan", str(path)])
    out = capsys.readouterr().out
    assert rc == 0
    assert "30 robots: length" in out and "  robot 0:" not in out


# --------------------------------------------------------------------------------------------
# walks built on the cell graph when HiGHS finds nothing in its time


def test_greedy_walks_meet_a_conjunction_of_literals(seed_model):
    from petriplan.planners.boolean import horizon_bounds
    from petriplan.planners.boolean.greedy import greedy_walks
    from petriplan.spec.boolean import evaluate, parse
    from petriplan.spec.clauses import to_clauses

    d, model = seed_model
    names = list(model.region_names)
    spec = parse("!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)", names)
    cf = to_clauses(spec)
    _, _, forbidden, _ = horizon_bounds(model, cf)
    runs, markings, firings = greedy_walks(model, spec, cf, forbidden)
    V = model.V.toarray().astype(bool)
    visited = {names[g] for g in np.flatnonzero(V @ markings.sum(axis=0) > 0)}
    ended = {names[g] for g in np.flatnonzero(V @ markings[-1] > 0)}
    assert evaluate(spec, visited, ended) and "Y2" not in visited
    C = (model.post - model.pre).toarray()
    for i in range(firings.shape[0]):
        assert (markings[i + 1] == markings[i] + C @ firings[i]).all()
    # not a conjunction of literals: no construction
    other = parse("Y1 | final(Y3)", names)
    assert greedy_walks(model, other, to_clauses(other), forbidden) is None


def test_a_limit_with_no_solver_plan_returns_the_built_walks(grid_scenario):
    """1 ms for every solve: HiGHS finds nothing, the built walks are the verified plan."""
    from petriplan.pipeline import plan_mission
    from petriplan.planners.boolean import BooleanOptions
    from petriplan.solve import SolveOptions

    opts = BooleanOptions(solver=SolveOptions(time_limit_s=1e-3), relaxation_budget_s=1e-3)
    result = plan_mission(grid_scenario, None, options=opts)
    plan = result.plan
    assert plan.status.value == "feasible", plan.message
    assert "walks built on the cell graph" in plan.message
    assert result.verdict.ok


def test_hard_temporal_plan_whose_team_cannot_move(capsys):
    """Found by the fuzzer: the product's team system over a chunk with no move at all indexed
    an empty array with a one-element mask (exit 1)."""
    rc = main(
        ["plan", str(EXAMPLES / "ltl_rmtool_env_test.yaml"), "--regex", "true"]
        + ["--collisions", "hard", "--cell-size", "0.5", "--time-limit", "5", "-q"]
    )
    err = capsys.readouterr().err
    assert rc in (0, 4) and "internal error" not in err, err


# --------------------------------------------------------------------------------------------
# unknown option values and solver bounds (issue 11's bugs found on the way)


def test_product_planner_refuses_unknown_suffix_and_method(seed_scenario):
    from petriplan.pipeline.temporal import plan_temporal

    with pytest.raises(InputError, match="unknown suffix 'alwyas'"):
        plan_temporal(seed_scenario, regex=".* ; Y4", planner="product", suffix="alwyas")
    with pytest.raises(InputError, match="`method` applies to the Petri-net planner"):
        plan_temporal(seed_scenario, regex=".* ; Y4", planner="product", method="stages")
    with pytest.raises(InputError, match="unknown suffix mode 'alwyas'"):
        plan_temporal(seed_scenario, regex=".* ; Y4", planner="petri", suffix="alwyas")


@pytest.mark.parametrize("backend", ["highs", "scipy"])
@pytest.mark.parametrize("integer", [False, True])
def test_objective_and_bound_carry_the_same_offset(backend, integer):
    """min x + 2y + 5 s.t. x + y >= 1.5, 0 <= x, y <= 3: the optimum is 1.5 + 5 (LP) or
    2 + 5 with integers (x = 2, y = 0); the bound of an optimal solve equals the objective."""
    import scipy.sparse as sp

    from petriplan.solve import MilpProblem, SolveOptions, solve

    problem = MilpProblem(
        c=np.array([1.0, 2.0]),
        A=sp.csr_matrix(np.array([[1.0, 1.0]])),
        row_lower=np.array([1.5]),
        row_upper=np.array([np.inf]),
        col_lower=np.zeros(2),
        col_upper=np.full(2, 3.0),
        integrality=np.array([integer, integer]),
        offset=5.0,
    )
    res = solve(problem, SolveOptions(backend=backend, lp_first=False))
    want = 7.0 if integer else 6.5
    assert res.objective == pytest.approx(want)
    assert res.bound == pytest.approx(want)
