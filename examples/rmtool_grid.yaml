# RMTool's grid example (examples/grid_20reg_10rob.env of the MATLAB toolbox): a 20 x 10 unit
# grid (200 places, 740 transitions) and ten robots on the left edge.  Regions Y1..Y10 form a
# wall at x in [9, 10] (Y6 is moved to [8, 9] x [3, 4]), leaving one free cell [9, 10] x [4, 5];
# Y11..Y20 are the cells of the right edge.  Mission: never touch the wall, and end with one
# robot in each right-edge cell.  RMTool solves it with k = 40.
name: rmtool-grid
workspace: [0, 0, 20, 10]
decomposition: {method: rectangular, cell_size: 1}
regions:
  Y1: {box: [9, 9, 10, 10]}
  Y2: {box: [9, 8, 10, 9]}
  Y3: {box: [9, 7, 10, 8]}
  Y4: {box: [9, 6, 10, 7]}
  Y5: {box: [9, 5, 10, 6]}
  Y6: {box: [8, 3, 9, 4]}
  Y7: {box: [9, 3, 10, 4]}
  Y8: {box: [9, 2, 10, 3]}
  Y9: {box: [9, 1, 10, 2]}
  Y10: {box: [9, 0, 10, 1]}
  Y11: {box: [19, 9, 20, 10]}
  Y12: {box: [19, 8, 20, 9]}
  Y13: {box: [19, 7, 20, 8]}
  Y14: {box: [19, 6, 20, 7]}
  Y15: {box: [19, 5, 20, 6]}
  Y16: {box: [19, 4, 20, 5]}
  Y17: {box: [19, 3, 20, 4]}
  Y18: {box: [19, 2, 20, 3]}
  Y19: {box: [19, 1, 20, 2]}
  Y20: {box: [19, 0, 20, 1]}
robots:
  - [0.5, 9.5]
  - [0.5, 8.5]
  - [0.5, 7.5]
  - [0.5, 6.5]
  - [0.5, 5.5]
  - [0.5, 4.5]
  - [0.5, 3.5]
  - [0.5, 2.5]
  - [0.5, 1.5]
  - [0.5, 0.5]
spec: >-
  !Y1 & !Y2 & !Y3 & !Y4 & !Y5 & !Y6 & !Y7 & !Y8 & !Y9 & !Y10 &
  final(Y11) & final(Y12) & final(Y13) & final(Y14) & final(Y15) &
  final(Y16) & final(Y17) & final(Y18) & final(Y19) & final(Y20)
