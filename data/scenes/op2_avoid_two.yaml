# The paper's operation (2) (Sec. VI, Fig. 14): avoid two objects to get ready to wrap a
# third. A crate beside the arm's start and a can above the target both stand in the
# way of the straight sweep to the grasp of the foam-wrapped box. Units: metres.
arm: octarm
start: {kappa: [-1.8, 3.3, -4.0], length: [0.30, 0.28, 0.35]}
wrap: 0.5
squeeze: 0.0
target: foam_box
objects:
  - {id: foam_box, polygon: [[0.017, 0.53], [-0.099, 0.641], [-0.259, 0.63], [-0.30, 0.445], [-0.18, 0.333], [-0.043, 0.41]]}
  - {id: can, circle: {center: [-0.17, 0.87], radius: 0.04}}
  - {id: crate, box: {center: [0.25, 0.75], size: [0.12, 0.08], yaw: 0.4}}
