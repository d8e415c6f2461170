# The physics module is optional: built where Debian's libmujoco-dev (MuJoCo 2.2) is
# found, never a dependency of the core library.
cgrasp_add_module(physics
  SOURCES src/LinkChain.cpp src/MujocoModel.cpp src/MujocoArm.cpp src/GraspSimulation.cpp
    src/PhysicsGraspExecutor.cpp
  PUBLIC_DEPS cgrasp::hw cgrasp::validity
  PRIVATE_DEPS mujoco::mujoco)
