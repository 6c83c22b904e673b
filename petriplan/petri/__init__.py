"""The team Petri net with outputs (places = cells, transitions = moves, tokens = robots)."""

from petriplan.petri.grid import Grid, grid_team_model
from petriplan.petri.runs import check_firings, firings_of_runs, markings_of_runs, token_runs
from petriplan.petri.team import TeamModel, net_from_graph, team_model

__all__ = [
    "Grid",
    "TeamModel",
    "check_firings",
    "firings_of_runs",
    "grid_team_model",
    "markings_of_runs",
    "net_from_graph",
    "team_model",
    "token_runs",
]
