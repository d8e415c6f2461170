cgrasp_add_test(test_hw
  SOURCES test_time_parameterization.cpp test_trajectory_sink.cpp
  LIBS cgrasp::hw)
