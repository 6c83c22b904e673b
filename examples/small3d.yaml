# A small 3D room (2.4 x 2.0 x 1.6 m) with one wall segment and three landing boxes: three
# drones must end one in each of A, B and C.  Quick to fly in real time over CRTP.
name: small3d
workspace: [0, 0, 0, 2.4, 2.0, 1.6]
obstacles:
  - {box: [1.0, 0.0, 0.0, 1.3, 1.1, 1.6]}
regions:
  A: {box: [0.2, 1.3, 0.4, 0.8, 1.8, 1.0]}
  B: {box: [1.6, 0.2, 0.4, 2.2, 0.8, 1.0]}
  C: {box: [1.6, 1.3, 0.4, 2.2, 1.8, 1.0]}
robots:
  - [0.3, 0.3, 0.5]
  - [0.6, 0.3, 0.5]
  - [0.3, 0.8, 0.5]
spec: "final(A) & final(B) & final(C)"
