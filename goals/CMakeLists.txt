cgrasp_add_module(goals
  SOURCES src/ObjectCircle.cpp src/TangentPairs.cpp src/GraspFamily.cpp src/GraspCaseSupport.cpp
          src/TangentCaseSolution.cpp src/TangentCellBounds.cpp src/TangentCasePolish.cpp
          src/TangentFamily.cpp src/TangentCases.cpp src/BaseArc.cpp src/OnCircleFamily.cpp
          src/OnCircleCases.cpp src/PairFamily.cpp src/GraspCases.cpp src/GraspGoal.cpp
          src/GraspContacts.cpp src/ForceClosure.cpp src/EnclosureBound.cpp
  PUBLIC_DEPS cgrasp::kinematics cgrasp::scene cgrasp::state_spaces ompl::ompl
  PRIVATE_DEPS Qhull::qhull_r)
