cgrasp_add_test(test_kinematics
  SOURCES test_planar_kinematics.cpp test_spatial_kinematics.cpp test_arm_file.cpp
          test_motion_bounds.cpp test_configuration_file.cpp
  LIBS cgrasp::kinematics)
