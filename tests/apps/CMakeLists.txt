cgrasp_add_test(test_apps SOURCES test_svg_cli.cpp test_plan_cli.cpp test_bad_input_cli.cpp LIBS nlohmann_json::nlohmann_json)

# The viewer page in a headless browser. Registered whether or not chromium is found, so
# that CI without it fails with a message rather than passing on nothing.
find_program(CGRASP_CHROMIUM NAMES chromium chromium-browser google-chrome-stable google-chrome
  DOC "Headless browser for the viewer test")
cgrasp_add_test(test_apps_viewer SOURCES test_viewer.cpp
  LIBS cgrasp::cgrasp nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps_viewer PRIVATE CGRASP_CHROMIUM="${CGRASP_CHROMIUM}"
  CGRASP_ARTIFACTS_DIR="${PROJECT_BINARY_DIR}/artifacts")

# The hot-code layout list still names the executable's functions (apps/CMakeLists.txt).
if(CGRASP_HAVE_GOLD_ORDERING)
  add_test(NAME apps_hot_code_order COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cgrasp>
    -DORDER=${PROJECT_SOURCE_DIR}/apps/hot_code/order.txt -DNM=${CMAKE_NM}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_hot_code_order.cmake)
endif()
