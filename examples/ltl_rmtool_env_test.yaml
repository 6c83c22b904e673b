# RMTool's env_test example (env_test.env of the MATLAB toolbox): a 40 x 10 workspace cut into a
# 2 x 8 grid of 5 x 5 cells (16 places), six regions and two robots.  RMTool's LTL mission
#
#   petriplan plan examples/ltl_rmtool_env_test.yaml --ltl "F y3 & F y4 & G !(y1 | y2 | y5 | y6)"
#
# is infeasible: the columns x in [5, 10] (y1, y2) and x in [30, 35] (y5, y6) wall both robots
# in, and both planners prove it (exit code 3).  Allowing the upper cells y2 and y6 makes it
# feasible:
#
#   petriplan plan examples/ltl_rmtool_env_test.yaml --ltl "F y3 & F y4 & G !(y1 | y5)"
name: rmtool-env-test
workspace: [0, 0, 40, 10]
decomposition: {method: rectangular, cell_size: 5}
regions:
  y1: {box: [5, 0, 10, 5]}
  y2: {box: [5, 5, 10, 10]}
  y3: {box: [10, 5, 15, 10]}
  y4: {box: [20, 5, 25, 10]}
  y5: {box: [30, 0, 35, 5]}
  y6: {box: [30, 5, 35, 10]}
robots:
  - [2.5, 7.5]
  - [37.5, 7.5]
spec: "!y1 & final(y2)"
