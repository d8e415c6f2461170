cgrasp_add_module(hw
  SOURCES src/TimeParameterization.cpp src/TrajectorySink.cpp
  PUBLIC_DEPS cgrasp::kinematics)
