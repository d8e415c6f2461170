cgrasp_add_test(test_physics
  SOURCES test_link_chain.cpp test_mujoco_model.cpp test_mujoco_arm.cpp test_grasp_simulation.cpp
    test_simulate_cli.cpp
  LIBS cgrasp::physics cgrasp::planners)
