"""The shipped examples' plans, recorded before the package was restructured (issue 11).

Each case is one command line on a shipped example; ``record.py`` runs them and writes each
plan file to ``tests/data/golden/<name>.json``; ``tests/test_golden.py`` runs them again and
compares what a refactoring must not change: the status, the decomposition, every robot's
cells and path, and the objective.
"""

from __future__ import annotations

SEED = "examples/seed.yaml"
GRID = "examples/rmtool_grid.yaml"
HOA = "examples/mission.hoa"
MAP = "examples/movingai/ht_chantry.map"
SCEN = "examples/movingai/ht_chantry-random-1.scen"

# name -> CLI arguments (before --out); "slow" cases are marked slow in the test.
CASES: dict[str, list[str]] = {
    "seed": ["plan", SEED],
    "seed-rectangular": ["plan", SEED, "--decomposition", "rectangular"],
    "seed-trapezoidal": ["plan", SEED, "--decomposition", "trapezoidal"],
    "seed-polytopal": ["plan", SEED, "--decomposition", "polytopal"],
    "seed-grid": ["plan", SEED, "--decomposition", "grid", "--cell-size", "1"],
    "seed-l1": ["plan", SEED, "--smooth", "l1"],
    "seed-euclid-radius": ["plan", SEED, "--smooth", "euclid", "--radius", "0.3"],
    "seed-entries": ["plan", SEED, "--formulation", "entries", "--k", "10"],
    "seed-hard": ["plan", SEED, "--collisions", "hard"],
    "seed-spec": ["plan", SEED, "--spec", "Y1 & final(Y5) & !Y2", "--decomposition", "rectangular"],
    "seed-ltl": ["plan", SEED, "--ltl", "F (Y1 & F Y3) & G !Y2"],
    "seed-regex": ["plan", SEED, "--regex", ".* ; Y1 ; [!Y2]* ; Y3"],
    "seed-buchi": ["plan", SEED, "--buchi", HOA],
    "grid": ["plan", GRID],
    "grid-k40": ["plan", GRID, "--k", "40"],
    "env-test": [
        "plan",
        "examples/ltl_rmtool_env_test.yaml",
        "--ltl",
        "F y3 & F y4 & G !(y1 | y5)",
    ],
    "env-test-product": [
        "plan",
        "examples/ltl_rmtool_env_test.yaml",
        "--ltl",
        "F y3 & F y4 & G !(y1 | y5)",
        "--planner",
        "product",
    ],
    "exemplu1": [
        "plan",
        "examples/ltl_rmtool_exemplu1.yaml",
        "--ltl",
        "F (y1 & y2 & y3) & !(y1 | y2) U (y1 & y2)",
    ],
    "exemplu2": [
        "plan",
        "examples/ltl_rmtool_exemplu2.yaml",
        "--ltl",
        "F (y2 & y4) & !(y2 & y4) U (y1 & y3)",
    ],
    "exemplu5": [
        "plan",
        "examples/ltl_rmtool_exemplu5.yaml",
        "--ltl",
        "G (F y1 & F y2 & F y3 & F y4) & G !y7 & F G (y5 & y6)",
    ],
    "lab3d": ["plan", "examples/lab3d.yaml"],
    "small3d": ["plan", "examples/small3d.yaml"],
    "route-seed": ["route", SEED, "--to", "18", "9", "--smooth", "euclid"],
    "route-seed-grid": [
        "route",
        SEED,
        "--to",
        "18",
        "9",
        "--decomposition",
        "grid",
        "--cell-size",
        "0.5",
    ],
    "movingai-20": ["movingai", MAP, SCEN, "--agents", "20"],
    "movingai-soft": ["movingai", MAP, SCEN, "--agents", "10", "--collisions", "soft"],
}

# commands that need Spot (skipped where it is not installed)
NEEDS_SPOT = {"seed-ltl", "env-test", "env-test-product", "exemplu1", "exemplu2", "exemplu5"}
