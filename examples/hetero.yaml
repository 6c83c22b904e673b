# A heterogeneous team: three ground robots and a drone.  Ground robots stay out of the lake
# (Water) and cannot cross the low wall that the drone flies over; the drone can go anywhere.
# Mission: the drone surveys the island in the lake (Survey) and ends at its Dock behind the
# wall, and at least two ground robots end in the Depot.  The ground robots reach the Depot
# only the long way: below the lake, up the channel between the lake and the wall, and round
# the wall's top end.
name: hetero
workspace: [0, 0, 20, 10]
robot_radius: 0.1
obstacles:
  - [[3, 4], [5, 4], [5, 6.5], [3, 6.5]]         # a building: blocks every robot
  - {box: [15, 0, 15.4, 6], blocks: [ground]}    # a low wall: the drone flies over it
types:
  ground: {radius: 0.25, speed: 0.5, avoid: [Water]}
  drone: {radius: 0.1, speed: 1.5}
regions:
  Water: [[7, 2], [13, 2], [13, 10], [7, 10]]
  Survey: [[9, 5], [11, 5], [11, 7], [9, 7]]       # an island in the lake
  Depot: [[17, 7.5], [19.5, 7.5], [19.5, 9.5], [17, 9.5]]
  Dock: [[17, 0.5], [19, 0.5], [19, 2.5], [17, 2.5]]
robots:
  - {name: g1, at: [1, 1], type: ground}
  - {name: g2, at: [2.5, 1], type: ground}
  - {name: g3, at: [1, 2.5], type: ground}
  - {name: d1, at: [2, 8], type: drone}
spec: "Survey@drone & final(Dock@drone) & count(final(Depot@ground)) >= 2"
