cgrasp_add_test(test_pipeline
  SOURCES test_arm_mask.cpp test_grasp_pipeline.cpp test_run_cli.cpp test_replanning.cpp
  LIBS cgrasp::pipeline nlohmann_json::nlohmann_json)
