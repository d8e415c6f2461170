# Replanning (docs/RUN.md, "Replanning from new frames"): the paper's operation (3). At
# 1 s the can slides into the sweep of the distal section, which must uncurl through it
# to reach the foam box; at 4 s it is taken away again. Blind, the arm runs into it; with
# new frames it halts, holds while no path exists, and goes on once the way is clear.
# `cgrasp render-depth --script` renders the frames (one every 0.25 s).
scene: op3_grasp_avoid.yaml
period: 0.25
duration: 24
moves:
  - {object: can, start: 1.0, end: 1.5, by: [0.23, -0.05]}
  - {object: can, start: 4.0, end: 4.5, by: [0.0, 0.30]}
