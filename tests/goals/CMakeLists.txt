cgrasp_add_test(test_goals
  SOURCES test_object_circle.cpp test_grasp_cases.cpp test_grasp_forward.cpp test_grasp_cover.cpp test_grasp_goal.cpp test_grasps_cli.cpp
          test_force_closure.cpp test_grasp_contacts.cpp test_enclosure_bound.cpp
  LIBS cgrasp::goals)
add_dependencies(test_goals cgrasp)
