# The bundled demo (`cgrasp demo`): the paper's operation (3), grasp and lift an object
# while avoiding another (Sec. VI, Fig. 12); a copy of op3_grasp_avoid.yaml.
arm: octarm
start: {kappa: [-1.8, 3.3, -4.0], length: [0.30, 0.28, 0.35]}
wrap: 0.8
squeeze: 0.01
target: foam_box
objects:
  - {id: foam_box, polygon: [[0.017, 0.53], [-0.099, 0.641], [-0.259, 0.63], [-0.30, 0.445], [-0.18, 0.333], [-0.043, 0.41]]}
  - {id: can, circle: {center: [-0.17, 0.87], radius: 0.04}}
