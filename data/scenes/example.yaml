# Example planning scene (CONVENTIONS.md §6): the OctArm on the table, a triangular target
# to grasp, a can and a crate to avoid. Units: metres, radians.
arm: octarm                  # built-in name, or a path relative to this file
start: {kappa: [0.0, 3.5, 0.0], length: [0.30, 0.30, 0.40]}
wrap: 0.5                    # fraction of the object circle's circumference to wrap (x pi r)
squeeze: 0.0                 # how far (m) the grasp may press into the target
target: box                  # id of the object to grasp
objects:
  - {id: box,   polygon: [[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]}
  - {id: can,   circle: {center: [-0.35, 0.30], radius: 0.05}}
  - {id: crate, box: {center: [0.1, 1.0], size: [0.2, 0.1], yaw: 0.3}}
