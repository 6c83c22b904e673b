# tests/test_sweep.py: the second point needs far more than its 5 s (+ 1 s grace)
# (cells of 0.25: a 6,400-cell grid); the first (cells of 4) fits;
# the sweep must record "timeout" and go on.
name: timeout
generator:
  kind: random
  width: 20
  height: 20
  n_obstacles: 0
  n_regions: 2
  n_robots: 3
  region_radius: 0.6
mission: visit-all
planner:
  decomposition: grid
  cell_size: [4, 0.25]
  time_limit: 100
limits:
  time: 5
  memory_mb: 4000
  grace: 1
