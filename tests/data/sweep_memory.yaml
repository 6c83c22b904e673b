# tests/test_sweep.py: the second point needs far more than its 400 MiB of address space
# (cells of 0.25: a 6,400-cell grid); the first (cells of 4) fits;
# the sweep must record "memory" and go on.
name: memory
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
  time: 60
  memory_mb: 400
  grace: 1
