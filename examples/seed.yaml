# A seed-like example after Mahulea & Kloetzer (IEEE TAC 2018): five regions of interest,
# two obstacles and three identical robots.  Mission: never enter Y2, pass through Y1 without
# stopping there, and end with one robot in each of Y3, Y4 and Y5.
name: seed
workspace: [0, 0, 20, 10]
obstacles:
  - [[5, 3], [7.5, 3], [7.5, 7], [5, 7]]
  - [[12, 0], [14, 0], [14, 4], [12, 4]]
regions:
  Y1: [[9, 6], [11.5, 9.5], [8, 9.5]]
  Y2: [[9, 1.5], [11, 1.5], [11, 5], [9, 5]]
  Y3: [[16, 7], [19, 7], [19, 9.5], [16, 9.5]]
  Y4: [[16, 0.5], [19.5, 0.5], [18, 3.5]]
  Y5: [[1, 7], [3.5, 7], [3.5, 9.5], [1, 9.5]]
robots:
  - [1, 1]
  - [3, 5.5]
  - [4, 1.5]
spec: "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)"
