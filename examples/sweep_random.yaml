# Random environments like RMTool's (rectangular workspace, box obstacles, convex regions),
# teams of 1 to 50 robots, two missions and two cell decompositions:
#   petriplan sweep examples/sweep_random.yaml --out random.parquet
#   petriplan sweep-plot random.parquet --out random-plots
# 7 team sizes x 2 missions x 2 decompositions = 28 points, x 5 seeds = 140 runs.
name: rmtool-random
generator:
  kind: random
  width: 20
  height: 10
  n_obstacles: 4
  n_regions: 4
  n_robots: [1, 2, 5, 10, 20, 35, 50]
  obstacle_size: [0.8, 2.5]
  region_radius: 1.0
mission: [visit-all, end-each]
planner:
  decomposition: [triangular, rectangular]
  collisions: soft
limits:
  time: 120          # seconds of wall clock a run (the planner's limit too); killed 5 s later
  memory_mb: 4096    # address space of a run's process
repeat: 5            # run r of a point has the seed 1 + r
seed: 1
