find_package(ZLIB REQUIRED)
cgrasp_add_test(test_perception
  SOURCES test_image_io.cpp test_png_io.cpp test_camera.cpp test_camera_info.cpp
          test_geometry.cpp test_detection.cpp test_real_frames.cpp test_perception_cli.cpp
  LIBS cgrasp::perception cgrasp::benchmarks nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(test_perception cgrasp)
