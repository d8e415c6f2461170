# The paper's operation (1) (Sec. VI, Figs. 12-13): grasp and lift one object. The
# target is a box wrapped in foam, large and irregular; the arm starts curled away to the
# right of the table. Units: metres.
arm: octarm
start: {kappa: [-1.8, 3.3, -4.0], length: [0.30, 0.28, 0.35]}
wrap: 0.8
squeeze: 0.01
target: foam_box
objects:
  - {id: foam_box, polygon: [[0.017, 0.53], [-0.099, 0.641], [-0.259, 0.63], [-0.30, 0.445], [-0.18, 0.333], [-0.043, 0.41]]}
