// Uses the installed library the way a downstream planner would: the arm, forward
// kinematics and the OMPL state space. Exits non-zero if anything disagrees.
#include <cgrasp/kinematics/ArmFile.h>
#include <cgrasp/kinematics/PlanarKinematics.h>
#include <cgrasp/state_spaces/ContinuumStateSpace.h>
#include <ompl/base/ScopedState.h>
#include <cmath>
#include <iostream>

int main() {
  const cgrasp::Arm arm = cgrasp::loadArm("octarm");
  auto space = std::make_shared<cgrasp::ContinuumStateSpace>(arm);
  space->setup();
  ompl::base::ScopedState<> state(space);
  const cgrasp::Configuration q{{1.0, 3.5, 5.0}, {0.35, 0.40, 0.45}};
  space->setConfiguration(state.get(), q);
  const auto tip = cgrasp::planarTips(space->configuration(state.get())).back();
  const auto expected = cgrasp::planarTips(q).back();
  const double error = (tip.point - expected.point).norm();
  std::cout << "consumer: " << arm.name() << " tip at (" << tip.point.x() << ", " << tip.point.y()
            << "), round-trip error " << error << " m\n";
  return error < 1e-12 ? 0 : 1;
}
