cgrasp_add_test(test_planners
  SOURCES test_ramp.cpp test_planner_registry.cpp test_grasp_planning.cpp test_seed.cpp
          test_replan.cpp
  LIBS cgrasp::planners)
