"""Sweeps: run a planner over the cartesian product of a sweep file's axes, one process a run,
and collect one results-table row per run (``petriplan sweep``, ``petriplan sweep-plot``)."""
