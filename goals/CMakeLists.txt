cgrasp_add_module(goals
  SOURCES src/ObjectCircle.cpp src/TangentPairs.cpp src/GraspFamily.cpp src/GraspCases.cpp
          src/GraspGoal.cpp
  PUBLIC_DEPS cgrasp::kinematics cgrasp::state_spaces ompl::ompl)
