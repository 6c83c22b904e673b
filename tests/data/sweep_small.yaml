# tests/test_sweep.py: 104 small runs (8 points x 13 seeds) for the process pool, the Dask
# cluster and the interrupted-then-resumed sweep: tiny workspaces, 1-2 robots, few cells.
name: small
generator:
  kind: random
  width: 6
  height: 4
  n_obstacles: 1
  n_regions: 2
  n_robots: [1, 2]
  obstacle_size: [0.5, 1.0]
  region_radius: 0.6
mission: [visit-all, end-each]
planner:
  decomposition: [triangular, trapezoidal]
limits:
  time: 60
  memory_mb: 2000
  grace: 5
repeat: 13
seed: 100
