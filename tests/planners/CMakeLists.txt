cgrasp_add_test(test_planners
  SOURCES test_ramp.cpp test_planner_registry.cpp test_grasp_planning.cpp
  LIBS cgrasp::planners)
