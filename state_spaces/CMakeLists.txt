cgrasp_add_module(state_spaces
  SOURCES src/ContinuumStateSpace.cpp
  PUBLIC_DEPS cgrasp::kinematics ompl::ompl)
