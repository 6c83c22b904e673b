# A 3D mission in the seed's flight lab (a 4 x 2.5 x 2.8 m area) for three Crazyflie 2.0
# drones: a wall with an opening, a table-like block and a hanging box; four regions of
# interest.  Mission: someone passes through B, nobody enters the no-fly
# zone N, and the drones end up at A, C and D.
name: lab3d
workspace: [0, 0, 0, 4, 2.5, 2.8]
obstacles:
  - {box: [1.8, 0.0, 0.0, 2.1, 1.4, 2.8]}     # a wall from the floor to the ceiling...
  - {box: [1.8, 1.4, 1.7, 2.1, 2.5, 2.8]}     # ...and its lintel: the opening is y 1.4-2.5, z 0-1.7
  - {box: [0.9, 0.3, 0.0, 1.5, 0.9, 0.7]}     # a table-like block
  - {polygon: [[2.8, 0.9], [3.4, 0.9], [3.4, 1.5], [2.8, 1.5]], z: [1.8, 2.8]}   # hanging box
regions:
  A: {box: [0.2, 1.6, 0.8, 0.8, 2.3, 1.4]}
  B: {box: [2.2, 1.6, 0.6, 2.8, 2.3, 1.4]}
  C: {box: [3.2, 0.2, 0.5, 3.8, 0.8, 1.2]}
  D: {polygon: [[3.1, 1.7], [3.8, 1.7], [3.8, 2.3], [3.1, 2.3]], z: [1.0, 1.6]}
  N: {box: [2.5, 0.2, 0.2, 3.0, 0.8, 1.6]}    # no-fly zone
robots:
  - [0.3, 0.3, 0.3]
  - [0.3, 1.2, 0.3]
  - [0.6, 2.2, 0.3]
spec: "B & !N & final(A) & final(C) & final(D)"
