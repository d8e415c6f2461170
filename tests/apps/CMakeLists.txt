cgrasp_add_test(test_apps SOURCES test_svg_cli.cpp test_plan_cli.cpp LIBS nlohmann_json::nlohmann_json)
