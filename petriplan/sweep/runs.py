"""One run of a sweep, planned in this process: the environment generated, the mission planned
through the same library calls as ``petriplan plan`` (:func:`~petriplan.pipeline.plan_mission`)
or ``petriplan movingai`` (:func:`~petriplan.planners.teams.tapf.plan_tapf` and the grid
check), and the run's results as a row of the table.

:func:`plan_run` is what the child process of :mod:`~petriplan.sweep.child` calls; it raises
what the planners raise (the child turns exceptions into a status).  Solvers run with one
thread.
"""

from __future__ import annotations

import resource
import sys
import time
from typing import TYPE_CHECKING, Any

from petriplan.errors import InputError

if TYPE_CHECKING:
    from petriplan.planners.result import Plan
    from petriplan.sweep.config import RunTask

__all__ = [
    "RESULT_COLUMNS",
    "free_cell_agents",
    "plan_run",
    "plan_fields",
    "peak_memory_mb",
    "preload",
]

#: the columns of a run's results (after the key, the point, the seed and the parameters)
RESULT_COLUMNS = (
    "mission_text",
    "status",
    "message",
    "error",
    "regions",
    "robots",
    "cells",
    "places",
    "transitions",
    "milp_variables",
    "milp_constraints",
    "milp_nonzeros",
    "objective",
    "distance",
    "moves",
    "makespan",
    "verified",
    "generate_seconds",
    "decompose_seconds",
    "plan_seconds",
    "verify_seconds",
    "total_seconds",
    "wall_seconds",
    "peak_memory_mb",
)


def peak_memory_mb() -> float:
    """This process's peak resident memory, MiB."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


def _solver(task: RunTask) -> Any:
    from petriplan.solve import SolveOptions

    p = task.params
    limit = p["time_limit"] if p["time_limit"] is not None else p["limit_time"]
    return SolveOptions(time_limit_s=limit, mip_rel_gap=p.get("mip_gap"), threads=1)


def plan_fields(plan: Plan) -> dict[str, Any]:
    """The row's fields of a plan: its status and message, net and MILP sizes, and costs."""
    from petriplan.planners.result import PlanMetrics

    st = plan.stats
    net, milp = st.net, st.milp
    m = st.metrics or PlanMetrics()
    objective = plan.objective if plan.objective is not None else m.objective
    return {
        "status": plan.status.value,
        "message": plan.message,
        "places": None if net is None else net.places,
        "transitions": None if net is None else net.transitions,
        "milp_variables": None if milp is None else milp.variables,
        "milp_constraints": None if milp is None else milp.equalities + milp.inequalities,
        "milp_nonzeros": None if milp is None else milp.nonzeros,
        "objective": None if objective is None else float(objective),
        "distance": None if m.distance is None else float(m.distance),
        "moves": m.moves,
        "makespan": m.makespan if m.makespan is not None else (plan.k if plan.has_plan else None),
    }


def _refuse_mixed(task: RunTask) -> None:
    """Options that do nothing for the run's collision mode are errors, as on the command
    line (``plan`` refuses them too)."""
    p = task.params
    hard = {"k": p["k"], "k_max": p["k_max"], "formulation": p["formulation"]}
    given = [n for n, v in hard.items() if v is not None]
    if p["collisions"] == "hard" and given:
        raise InputError(f"planner.{given[0]} applies to collisions: soft", field=given[0])
    if p["collisions"] == "soft" and p["stages"] is not None:
        raise InputError("planner.stages applies to collisions: hard", field="stages")


def _plan_random(task: RunTask) -> dict[str, Any]:
    from petriplan.pipeline import plan_mission
    from petriplan.planners.boolean import BooleanOptions, HardOptions
    from petriplan.scenario.generate import random_scenario
    from petriplan.spec.boolean import format_formula
    from petriplan.sweep.missions import expand_mission

    p = task.params
    _refuse_mixed(task)
    t0 = time.perf_counter()
    scenario = random_scenario(
        task.seed,
        width=p["width"],
        height=p["height"],
        n_obstacles=p["n_obstacles"],
        n_regions=p["n_regions"],
        n_robots=p["n_robots"],
        obstacle_size=(p["obstacle_size"][0], p["obstacle_size"][1]),
        region_radius=p["region_radius"],
        axis_aligned=p["axis_aligned"],
        snap=p["snap"],
        name=f"sweep-{task.key}",
    )
    t1 = time.perf_counter()
    spec = expand_mission(p["mission"], scenario.region_names, len(scenario.robots))
    formula = scenario.parse_spec(spec, source="mission")
    solver = _solver(task)
    extra = {} if p["formulation"] is None else {"formulation": p["formulation"]}
    options = BooleanOptions(k=p["k"], k_max=p["k_max"], solver=solver, **extra)
    hard = HardOptions(stages=p["stages"], solver=solver) if p["collisions"] == "hard" else None
    result = plan_mission(
        scenario,
        formula,
        decomposition=p["decomposition"],
        cell_size=p["cell_size"],
        max_cells=p["max_cells"],
        options=options,
        smooth=p["smooth"],
        radius=p["radius"],
        collisions=p["collisions"],
        hard_options=hard,
    )
    tm = result.timings
    return {
        "mission_text": format_formula(formula),
        **plan_fields(result.plan),
        "regions": len(scenario.region_names),
        "robots": len(scenario.robots),
        "cells": result.decomposition.n_cells,
        "verified": None if result.verdict is None else bool(result.verdict.ok),
        "generate_seconds": t1 - t0,
        "decompose_seconds": tm["decompose_seconds"] + tm["model_seconds"],
        "plan_seconds": tm["plan_seconds"],
        "verify_seconds": tm["smooth_seconds"] + tm["verify_seconds"],
    }


def _movingai_plan(task: RunTask, grid: Any, starts: Any, goals: Any) -> Plan:
    p = task.params
    solver = _solver(task)
    if p["collisions"] == "soft":
        from petriplan.planners.boolean import BooleanOptions, plan_boolean
        from petriplan.spec.boolean import And, Final

        regions = {f"G{i}": [int(c)] for i, c in enumerate(goals)}
        model = grid.team_model(starts, regions)
        spec = And(tuple(Final(name) for name in regions)) if len(regions) > 1 else Final("G0")
        return plan_boolean(model, spec, BooleanOptions(solver=solver))
    if p["method"] == "tswap":
        from petriplan.planners.teams.swap import plan_swap

        return plan_swap(grid.team_model(starts), goals, coords=grid.rows_cols)
    from petriplan.planners.teams.tapf import TapfOptions, plan_tapf

    options = TapfOptions(
        method=p["method"],
        solver=p["solver"],
        time_limit_s=solver.time_limit_s,
        compress=p["retime"],
        highs=solver,
    )
    return plan_tapf(grid.team_model(starts), goals, options=options)


def free_cell_agents(grid: Any, n: int, seed: int) -> tuple[Any, Any]:
    """``n`` distinct start cells and, independently, ``n`` distinct goal cells drawn (seeded)
    among the free cells of the grid's largest connected part (the agents of a MovingAI sweep
    without a ``.scen`` file).

    Raises
    ------
    InputError
        When the part has fewer than ``n`` cells.
    """
    import numpy as np
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    p = grid.pairs
    g = coo_matrix((np.ones(len(p)), (p[:, 0], p[:, 1])), shape=(grid.n_cells,) * 2)
    _, comp = connected_components(g, directed=False)
    part = np.flatnonzero(comp == np.bincount(comp).argmax())
    if n > len(part):
        raise InputError(
            f"{n} agents do not fit in the {len(part)} free cells of the map's largest part",
            field="agents",
        )
    rng = np.random.default_rng(seed)
    return rng.choice(part, n, replace=False), rng.choice(part, n, replace=False)


def _plan_movingai(task: RunTask) -> dict[str, Any]:
    import numpy as np

    from petriplan.io.movingai import read_map, read_scen, select_agents
    from petriplan.petri.conflicts import check_grid_paths
    from petriplan.petri.grid import Grid

    p = task.params
    t0 = time.perf_counter()
    gmap = read_map(task.files["map"])
    if "scen" in task.files:
        scen = read_scen(task.files["scen"], gmap)
        seed = task.seed if p["select"] == "seeded" else None
        starts, goals = select_agents(scen, gmap, p["agents"], seed=seed)
    t1 = time.perf_counter()
    grid = Grid(gmap.free)
    if "scen" not in task.files:
        starts, goals = free_cell_agents(grid, p["agents"], task.seed)
    t2 = time.perf_counter()
    plan = _movingai_plan(task, grid, starts, goals)
    t3 = time.perf_counter()
    verified = None
    if plan.has_plan and plan.runs is not None:
        rc = grid.rows_cols

        def xy(cells: np.ndarray) -> np.ndarray:
            return np.stack([rc[cells, 1], rc[cells, 0]], axis=1)

        verdict = check_grid_paths(
            grid.free, grid.centres[plan.runs], starts_xy=xy(starts), goals_xy=xy(goals)
        )
        verified = bool(verdict.ok)
    t4 = time.perf_counter()
    return {
        "mission_text": "goals",
        **plan_fields(plan),
        "regions": None,
        "robots": int(len(starts)),
        "cells": grid.n_cells,
        "verified": verified,
        "generate_seconds": t1 - t0,
        "decompose_seconds": t2 - t1,
        "plan_seconds": t3 - t2,
        "verify_seconds": t4 - t3,
    }


def preload(kind: str, method: str | None = None) -> None:
    """Import the modules a run of ``kind`` plans with (and load TSWAP's compiled kernels for
    ``method: tswap``), so that the run's times leave out the imports (as ``petriplan plan``'s
    statistics do)."""
    import importlib

    if method == "tswap":
        from petriplan.planners.teams.swap import load_kernels

        load_kernels()
    names = (
        ("petriplan.pipeline.boolean", "petriplan.scenario.generate", "petriplan.planners.boolean")
        if kind == "random"
        else ("petriplan.io.movingai", "petriplan.petri.grid", "petriplan.planners.teams.tapf")
    )
    for name in (*names, "petriplan.petri.conflicts", "petriplan.spec.boolean"):
        importlib.import_module(name)


def plan_run(task: RunTask) -> dict[str, Any]:
    """Generate, plan and check one run in this process.

    Parameters
    ----------
    task : RunTask
        The run.

    Returns
    -------
    dict
        The :data:`RESULT_COLUMNS` the run fills in (``wall_seconds`` aside, which the process
        that started this one measures).

    Raises
    ------
    InputError, InternalError, MemoryError
        As the generator and the planners raise them.
    """
    t0 = time.perf_counter()
    out = _plan_random(task) if task.kind == "random" else _plan_movingai(task)
    out["total_seconds"] = time.perf_counter() - t0
    out["peak_memory_mb"] = peak_memory_mb()
    return out
