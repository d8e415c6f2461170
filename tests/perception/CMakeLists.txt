cgrasp_add_test(test_perception
  SOURCES test_image_io.cpp test_camera.cpp test_geometry.cpp test_detection.cpp
          test_perception_cli.cpp
  LIBS cgrasp::perception nlohmann_json::nlohmann_json)
add_dependencies(test_perception cgrasp)
