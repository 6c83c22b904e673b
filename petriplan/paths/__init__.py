"""From robot runs (cell sequences) to continuous trajectories."""

from petriplan.paths.trajectories import midpoint_paths, path_length

__all__ = ["midpoint_paths", "path_length"]
