#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

using namespace cgrasp;

namespace {
// The largest displacement of any backbone point (fixed fraction of its section)
// between q and q', sampled densely: the quantity the bound must dominate.
double sampledDisplacement(const Configuration& a, const Configuration& b) {
  double worst = 0.0;
  for (int i = 0; i < a.sections(); ++i) {
    for (int k = 0; k <= 20; ++k) {
      const double f = k / 20.0;
      const Eigen::Vector3d pa = spatialPointOnSection(a, i, f * a.length[i]);
      const Eigen::Vector3d pb = spatialPointOnSection(b, i, f * b.length[i]);
      worst = std::max(worst, (pa - pb).norm());
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("the displacement bound dominates every point's motion along the interpolation") {
  const Arm arm = loadArm("octarm");
  std::mt19937 rng(11);
  auto pick = [&](const Range& r) {
    return std::uniform_real_distribution<double>(r.min, r.max)(rng);
  };
  for (int trial = 0; trial < 300; ++trial) {
    Configuration a(3), b(3);
    for (int i = 0; i < 3; ++i) {
      a.kappa[i] = pick(arm.section(i).kappa);
      a.length[i] = pick(arm.section(i).length);
      // Small and large steps alike.
      const double scale = trial % 2 ? 1.0 : 0.02;
      b.kappa[i] = a.kappa[i] + scale * (pick(arm.section(i).kappa) - a.kappa[i]);
      b.length[i] = a.length[i] + scale * (pick(arm.section(i).length) - a.length[i]);
      if (trial % 3 == 0) {
        a.phi[i] = std::uniform_real_distribution<double>(-3, 3)(rng);
        b.phi[i] = a.phi[i] + scale * std::uniform_real_distribution<double>(-3, 3)(rng);
      }
    }
    const double bound = displacementBound(a, b);
    for (int k = 1; k <= 10; ++k) {
      const Configuration mid = interpolate(a, b, k / 10.0);
      CHECK(sampledDisplacement(a, mid) <= bound * k / 10.0 * (1 + 1e-9) + 1e-12);
    }
  }
}

TEST_CASE("global sensitivities dominate the local ones") {
  const Arm arm = loadArm("octarm");
  const auto global = globalSensitivities(arm);
  const Configuration a = arm.midConfiguration();
  Configuration b = a;
  b.kappa[0] += 0.1;
  CHECK(displacementBound(a, b) <= 0.1 * global[0].kappa);
  CHECK(displacementBound(a, a) == 0.0);
}
