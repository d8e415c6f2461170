# The scene model and its file (no FCL or OMPL: perception uses it), then the checkers.
cgrasp_add_module(scene
  SOURCES src/Scene.cpp src/SceneWriter.cpp
  PUBLIC_DEPS cgrasp::kinematics
  PRIVATE_DEPS yaml-cpp)
cgrasp_add_module(validity
  SOURCES src/PlanarGeometry.cpp src/CollisionChecker.cpp
          src/ExactPlanarChecker.cpp src/ArcCapsules.cpp src/ConvexDecomposition.cpp
          src/FclChecker.cpp src/StateValidity.cpp src/CertifiedMotionValidator.cpp
          src/CountingChecker.cpp
  PUBLIC_DEPS cgrasp::scene cgrasp::kinematics cgrasp::state_spaces ompl::ompl fcl
  PRIVATE_DEPS yaml-cpp)
