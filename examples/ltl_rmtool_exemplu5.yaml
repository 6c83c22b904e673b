# RMTool's exemplu5.rmt: a 20 x 10 workspace, seven regions, two robots.  RMTool's LTL mission
# is not co-safe (reactivity): visit y1..y4 again and again, never y7, and eventually stay in
# y5 and y6 at once.  With two robots no stop satisfies it, so the plan ends in a suffix
# cycle that the team repeats forever:
#
#   petriplan plan examples/ltl_rmtool_exemplu5.yaml --ltl "G (F y1 & F y2 & F y3 & F y4) & G !y7 & F G (y5 & y6)"
name: rmtool-exemplu5
workspace: [0, 0, 20, 10]
regions:
  y1: [[2.737, 3.736], [3.434, 2.155], [7.041, 2.936]]
  y2: [[4.636, 8.282], [4.066, 6.3], [5.522, 7.245]]
  y3: [[10.68, 7.409], [8.022, 5.009], [11.661, 4.627]]
  y4: [[10.269, 2.264], [9.921, 0.827], [12.516, 1.209]]
  y5: [[15.839, 7.136], [14.288, 5.464], [16.472, 5.1]]
  y6: [[17.453, 6.555], [14.541, 4.5], [17.769, 4.445]]
  y7: [[17.136, 2.882], [15.396, 1.9], [17.896, 1.227]]
robots:
  - [1.472, 6.1]
  - [16.313, 0.773]
