"""The choices and defaults the command line offers, as plain literals.

Building the parser must not import numpy, scipy, shapely, ... (``petriplan --version`` and
``--help`` stay fast), so the option choices are spelled here rather than imported from the
library modules that implement them.  ``tests/test_startup.py`` checks that every tuple here
equals the library's own, so the two cannot drift apart.
"""

from __future__ import annotations

#: petriplan.paths.optimize.OBJECTIVES: waypoint smoothing objectives
OBJECTIVES = ("midpoint", "l1", "l2sq", "linf", "euclid")
#: petriplan.paths.route.ROUTE_COSTS: what a single-robot route minimises
ROUTE_COSTS = ("hops", "centroid", "edge-midpoint", "portals")
#: petriplan.paths.robots.TIME_LAWS: how robots' motions are timed in an animation
TIME_LAWS = ("synchronised", "unsynchronised", "auto")
#: petriplan.geometry.METHODS: the 2D cell decompositions
DECOMPOSITION_METHODS = ("triangular", "rectangular", "trapezoidal", "polytopal", "grid")
#: petriplan.geometry.DEFAULT_MAX_CELLS: the default bound on a decomposition's cells
DEFAULT_MAX_CELLS = 200_000
#: petriplan.planners.boolean.options.FORMULATIONS: the Boolean MILP's trajectory rows
FORMULATIONS = ("crossings", "entries", "seed")
#: petriplan.solve.BACKENDS: the MILP back-ends
SOLVER_BACKENDS = ("highs", "scipy")
#: petriplan.planners.temporal.options.COLLISIONS: collision modes (Boolean and temporal)
COLLISIONS = ("soft", "hard")
#: petriplan.pipeline.temporal.PLANNERS: the temporal planners
#: petriplan.planners.teams.tapf.METHODS / SOLVERS: the large-team planner's flows
TAPF_METHODS = ("stages", "time-expanded")
#: petriplan.planners.teams.swap.GRID_METHODS: movingai's --method (the flows, then TSWAP)
GRID_METHODS = (*TAPF_METHODS, "tswap")
TAPF_SOLVERS = ("network", "highs")
PLANNERS = ("petri", "product")
#: the defaults of BooleanOptions and LtlPetriOptions that the help names
DEFAULT_LAMBDA = 1.0
DEFAULT_MU = 1000.0
#: BooleanOptions.max_variables, LtlPetriOptions.max_variables, ProductOptions.max_states
DEFAULT_MAX_VARIABLES = 3_000_000
DEFAULT_TEMPORAL_MAX_VARIABLES = 2_000_000
DEFAULT_MAX_STATES = 5_000_000
