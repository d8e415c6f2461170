# A Kinect v1-like depth camera above the OctArm's table (paper, Fig. 1), looking straight
# down. Pinhole model of the 640x480 depth stream (fx = fy = 525 px, the usual factory
# values; no lens distortion). Units: metres, pixels.
#
# Pose in the arm base frame (CONVENTIONS.md §1: the table is the x-z plane, y up): the optical
# centre is 1.2 m above the table at z = 0.7, over the middle of the workspace. Image columns
# run along +x and rows along +z, so the view covers about x in [-0.73, 0.73] and
# z in [0.15, 1.25] of the table.
width: 640
height: 480
intrinsics: {fx: 525.0, fy: 525.0, cx: 319.5, cy: 239.5}
extrinsics:
  translation: [0.0, 1.2, 0.7]
  # Columns are the camera's x (image right), y (image down) and z (view) axes in the base
  # frame: x -> +x, y -> +z, z -> -y (down at the table).
  rotation: [[1.0, 0.0, 0.0],
             [0.0, 0.0, -1.0],
             [0.0, 1.0, 0.0]]
depth_scale: 0.001        # 16-bit depth images are in millimetres, as the Kinect streams them
depth_range: [0.5, 4.0]   # m; the Kinect v1 reads nothing nearer or farther
