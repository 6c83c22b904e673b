"""The team Petri net with outputs (places = cells, transitions = moves, tokens = robots)."""

from petriplan.petri.runs import check_firings, markings_of_runs, token_runs
from petriplan.petri.team import TeamModel, net_from_graph, team_model

__all__ = [
    "TeamModel",
    "check_firings",
    "markings_of_runs",
    "net_from_graph",
    "team_model",
    "token_runs",
]
