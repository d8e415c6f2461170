cgrasp_add_test(test_validity
  SOURCES test_geometry.cpp test_checkers.cpp test_scene.cpp test_motion.cpp test_check_cli.cpp
  LIBS cgrasp::validity cgrasp::benchmarks nlohmann_json::nlohmann_json)
add_dependencies(test_validity cgrasp)
