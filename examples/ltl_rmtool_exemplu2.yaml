# RMTool's exemplu2.rmt: a 20 x 10 workspace, six regions, three robots.  RMTool's LTL mission
# (eventually y2 and y4 at once; before that, y1 and y3 at once, and not y2 and y4 together):
#
#   petriplan plan examples/ltl_rmtool_exemplu2.yaml --ltl "F (y2 & y4) & !(y2 & y4) U (y1 & y3)"
name: rmtool-exemplu2
workspace: [0, 0, 20, 10]
regions:
  y1: [[3.564, 7.456], [3.478, 4.426], [6.392, 4.544], [6.335, 7.279]]
  y2: [[14.473, 8.279], [12.655, 5.485], [16.118, 4.485]]
  y3: [[5.123, 6.191], [4.978, 2.897], [8.153, 2.897], [8.24, 6.132]]
  y4: [[15.974, 7.368], [13.463, 4.015], [18.369, 3.809]]
  y5: [[9.423, 4.25], [6.797, 4.309], [6.912, 1.368], [9.509, 1.279]]
  y6: [[10.0, 9.191], [8.672, 7.368], [10.693, 7.574]]
robots:
  - [1.284, 1.132]
  - [18.543, 1.015]
  - [3.613, 8.998]
