# The MovingAI scale family: anonymous teams on the benchmark maps, hard collision avoidance
# (one robot a cell, no swaps), starts and goals drawn (seeded) among the free cells of each
# map's largest part.  Map paths are relative to the directory the command runs in (the
# repository's root here):
#   petriplan sweep examples/sweep_movingai.yaml --out movingai.parquet
# 4 maps x 4 team sizes x 2 planners = 32 points, x 3 seeds = 96 runs; sweep-plot draws the
# cost (distance) ratios of TSWAP over the stage flow.
name: movingai-scale
generator:
  kind: movingai
  map:
    - ../shared/data/movingai/random-64-64-20.map
    - ../shared/data/movingai/warehouse-20-40-10-2-2.map
    - ../shared/data/movingai/den520d.map
    - ../shared/data/movingai/brc202d.map
  agents: [100, 500, 1000, 2000]
planner:
  collisions: hard
  method: [stages, tswap]
limits:
  time: 300
  memory_mb: 8192
repeat: 3
seed: 1
