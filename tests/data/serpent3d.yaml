# A serpentine corridor: one drone weaves through nine walls to G; its path needs more
# poly4d pieces than the 4 KiB trajectory memory holds (31), so it is uploaded compressed.
name: serpent3d
workspace: [0, 0, 0, 4.9, 1.7, 1.2]
obstacles:
  - {box: [0.50, 0.0, 0.0, 0.60, 1.2, 1.2]}
  - {box: [0.95, 0.5, 0.0, 1.05, 1.7, 1.2]}
  - {box: [1.40, 0.0, 0.0, 1.50, 1.2, 1.2]}
  - {box: [1.85, 0.5, 0.0, 1.95, 1.7, 1.2]}
  - {box: [2.30, 0.0, 0.0, 2.40, 1.2, 1.2]}
  - {box: [2.75, 0.5, 0.0, 2.85, 1.7, 1.2]}
  - {box: [3.20, 0.0, 0.0, 3.30, 1.2, 1.2]}
  - {box: [3.65, 0.5, 0.0, 3.75, 1.7, 1.2]}
  - {box: [4.10, 0.0, 0.0, 4.20, 1.2, 1.2]}
regions:
  G: {box: [4.55, 0.1, 0.3, 4.85, 0.45, 0.8]}
robots:
  - [0.2, 0.2, 0.5]
spec: "final(G)"
