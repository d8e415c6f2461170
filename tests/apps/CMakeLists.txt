cgrasp_add_test(test_apps SOURCES test_svg_cli.cpp test_plan_cli.cpp test_bad_input_cli.cpp LIBS nlohmann_json::nlohmann_json)

# The viewer page in a headless browser. Registered whether or not chromium is found, so
# that CI without it fails with a message rather than passing on nothing.
find_program(CGRASP_CHROMIUM NAMES chromium chromium-browser google-chrome-stable google-chrome
  DOC "Headless browser for the viewer test")
cgrasp_add_test(test_apps_viewer SOURCES test_viewer.cpp
  LIBS cgrasp::cgrasp nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps_viewer PRIVATE CGRASP_CHROMIUM="${CGRASP_CHROMIUM}"
  CGRASP_ARTIFACTS_DIR="${PROJECT_BINARY_DIR}/artifacts")
