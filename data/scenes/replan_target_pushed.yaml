# Replanning (docs/RUN.md, "Replanning from new frames"): the paper's operation (3), its
# foam box pushed 4 cm aside at 3 s while the arm curls towards it, as the paper saw its
# target move. Blind, the arm closes its wrap where the box was; with new frames it
# halts and plans a grasp of the box where it is. Frames every 0.25 s.
scene: op3_grasp_avoid.yaml
period: 0.25
duration: 24
moves:
  - {object: foam_box, start: 3.0, end: 3.5, by: [-0.04, -0.01]}
