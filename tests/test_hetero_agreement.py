"""The coloured net's planner against the product baseline on random small heterogeneous
instances (issue 12): the same feasibility on every instance, and the same cost where both
are optimal.

The product baseline (:mod:`petriplan.planners.temporal.product`) searches the product of the
team's transition system and the mission's automaton exactly (shortest total distance); the
Petri-net planner plans on the coloured net (a class a type, a robot the mission names its own
class).  Instances: a 6 x 4 world of unit cells, a lake that the second type avoids,
two or three robots of two types, and a mission drawn from templates that name types and
robots.  Seeded: the same 24 instances every run (21 feasible, 3 infeasible).
"""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.pipeline.temporal import plan_temporal
from petriplan.scenario import scenario_from_dict

pytest.importorskip("spot")

TEMPLATES = [
    "F {A}@{t0}",
    "F {A}@{t1}",
    "F {A}@{r0} & F {B}@{t1}",
    "F ({A}@{t0} & F {B}@{r1})",
    "F {W}@{t1}",  # the second type avoids the lake: infeasible unless a robot of it starts there
    "F {W}@{t0} & G !{B}@{t1}",
    "F ({A}@{r1}) & F ({B}@{r0})",
    "G !{W} & F {A}@{t1}",
]


def instance(seed: int):
    rng = np.random.default_rng(seed)
    cells = [(x, y) for x in range(6) for y in range(4)]
    picks = rng.choice(len(cells), size=6, replace=False)
    box = {n: cells[int(i)] for n, i in zip(("A", "B", "Lake"), picks[:3], strict=True)}
    regions = {n: {"box": [x, y, x + 1, y + 1]} for n, (x, y) in box.items()}
    n_robots = int(rng.integers(2, 4))
    starts = [cells[int(i)] for i in picks[3 : 3 + n_robots]]
    robots = [
        {"name": f"r{i}", "at": [x + 0.5, y + 0.5], "type": "t0" if i % 2 == 0 else "t1"}
        for i, (x, y) in enumerate(starts)
    ]
    if n_robots == 2:
        robots[1]["type"] = "t1"
    data = {
        "name": f"agree-{seed}",
        "workspace": [0, 0, 6, 4],
        "types": {"t0": {}, "t1": {"avoid": ["Lake"]}},
        "regions": regions,
        "robots": robots,
    }
    spec = TEMPLATES[seed % len(TEMPLATES)].format(
        A="A", B="B", W="Lake", t0="t0", t1="t1", r0="r0", r1="r1"
    )
    return scenario_from_dict(data), spec


RECT = {"decomposition": "rectangular", "cell_size": 1.0}


@pytest.mark.parametrize("seed", range(24))
def test_petri_and_product_agree(seed):
    sc, spec = instance(seed)
    petri = plan_temporal(sc, ltl=spec, planner="petri", mu=0.0, **RECT)
    product = plan_temporal(sc, ltl=spec, planner="product", **RECT)
    assert petri.plan.has_plan == product.plan.has_plan, (spec, petri.plan.message)
    if not product.plan.has_plan:
        return
    assert petri.verdict.ok and product.verdict.ok
    d_petri = petri.plan.stats.metrics.distance
    d_product = product.plan.stats.metrics.distance
    # the product's plan is the shortest (proven); the Petri-net planner does not prove its
    # plans optimal over every horizon ("feasible"), but on these instances it finds the same
    # distance
    assert product.plan.status.value == "optimal"
    assert d_petri == pytest.approx(d_product, abs=1e-6), (spec, d_petri, d_product)
