find_package(ZLIB REQUIRED)
cgrasp_add_test(test_hw
  SOURCES test_time_parameterization.cpp test_trajectory_sink.cpp test_wire_protocol.cpp
    test_simulated_controller.cpp test_trajectory_follower.cpp test_udp_loopback.cpp
    test_wire_fuzz.cpp test_hw_cli.cpp
  LIBS cgrasp::hw ZLIB::ZLIB)
