cgrasp_add_module(hw
  SOURCES src/TimeParameterization.cpp src/TrajectorySink.cpp src/TrajectoryCheck.cpp
    src/WireProtocol.cpp src/ArmInterface.cpp src/ArmDynamics.cpp src/SetpointGate.cpp
    src/SimulatedController.cpp src/SimulatedArm.cpp src/UdpEndpoint.cpp src/UdpArm.cpp
    src/UdpArmController.cpp src/TrajectoryFollower.cpp src/GraspExecutor.cpp
  PUBLIC_DEPS cgrasp::kinematics cgrasp::scene)
find_package(Threads REQUIRED)
target_link_libraries(cgrasp_hw PUBLIC Threads::Threads)
