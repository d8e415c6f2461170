cgrasp_add_module(validity
  SOURCES src/Scene.cpp src/PlanarGeometry.cpp src/CollisionChecker.cpp
          src/ExactPlanarChecker.cpp src/ArcCapsules.cpp src/ConvexDecomposition.cpp
          src/FclChecker.cpp src/StateValidity.cpp src/CertifiedMotionValidator.cpp
          src/CountingChecker.cpp
  PUBLIC_DEPS cgrasp::kinematics cgrasp::state_spaces ompl::ompl fcl
  PRIVATE_DEPS yaml-cpp)
