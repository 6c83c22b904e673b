# RMTool's exemplu1_paper.rmt: a 20 x 10 workspace, two overlapping triangles y1 and y2, a
# quadrilateral y3 and two robots.  RMTool's LTL mission (a robot in y1 and y2 at once and, at
# the same time, one in y3; before y1 & y2 is reached, no robot in y1 or y2):
#
#   petriplan plan examples/ltl_rmtool_exemplu1.yaml --ltl "F (y1 & y2 & y3) & !(y1 | y2) U (y1 & y2)"
name: rmtool-exemplu1
workspace: [0, 0, 20, 10]
regions:
  y1: [[13.03, 6.838], [11.472, 4.397], [14.502, 3.868]]
  y2: [[14.762, 5.868], [12.626, 2.926], [16.263, 2.485]]
  y3: [[4.805, 7.956], [2.266, 6.779], [4.372, 4.279], [5.786, 6.132]]
robots:
  - [11.068, 1.456]
  - [6.508, 3.279]
