cgrasp_add_module(planners
  SOURCES src/GraspConnect.cpp src/GraspPathSimplifier.cpp src/GraspPlanning.cpp src/GraspProblem.cpp src/PreGrasp.cpp src/SceneGenerator.cpp
          src/PlannerRegistry.cpp src/RAMP.cpp
  PUBLIC_DEPS cgrasp::goals cgrasp::validity cgrasp::state_spaces ompl::ompl)
