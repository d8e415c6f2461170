cgrasp_add_module(planners
  SOURCES src/PlannerRegistry.cpp src/RAMP.cpp
  PUBLIC_DEPS cgrasp::state_spaces ompl::ompl)
