cgrasp_add_module(kinematics
  SOURCES src/Arm.cpp src/ArmFile.cpp src/Configuration.cpp src/ConfigurationFile.cpp src/MotionBounds.cpp
          src/PlanarKinematics.cpp src/SpatialKinematics.cpp
  PUBLIC_DEPS cgrasp::common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)
