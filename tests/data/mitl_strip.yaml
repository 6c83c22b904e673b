# a 10 x 4 strip for the MITL planner's tests: the goal at the far end, Y2 in between
name: strip
workspace: [0, 0, 10, 4]
regions:
  Goal: [[8, 0], [10, 0], [10, 2], [8, 2]]
  Y2: [[4, 0], [6, 0], [6, 2], [4, 2]]
  Home: [[0, 2], [2, 2], [2, 4], [0, 4]]
robots:
  - [1, 1]
  - [1, 3]
