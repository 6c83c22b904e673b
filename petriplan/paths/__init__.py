"""From robot runs (cell sequences) to continuous trajectories and their time laws."""

from petriplan.paths.timing import sample, synchronised_times, timed_waypoints
from petriplan.paths.trajectories import (
    Trajectory,
    midpoint_paths,
    midpoint_trajectories,
    path_length,
)

__all__ = [
    "Trajectory",
    "midpoint_paths",
    "midpoint_trajectories",
    "path_length",
    "sample",
    "synchronised_times",
    "timed_waypoints",
]
