#include <ompl/base/ScopedState.h>
#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

using namespace cgrasp;
namespace ob = ompl::base;

TEST_CASE("the continuum state space passes OMPL's sanity checks") {
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  space->setup();
  CHECK(space->getDimension() == 6);
  CHECK_NOTHROW(space->sanityChecks());
  CHECK(space->hasDefaultProjection());
}

TEST_CASE("physical accessors round-trip and the bounds are the arm's ranges") {
  const Arm arm = loadArm("octarm");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  space->setup();
  ob::ScopedState<> s(space);
  const Configuration q{{-1.0, 3.5, 7.0}, {0.3, 0.4, 0.5}};
  space->setConfiguration(s.get(), q);
  const Configuration back = space->configuration(s.get());
  CHECK((back.kappa - q.kappa).norm() < 1e-15);
  CHECK((back.length - q.length).norm() < 1e-15);
  CHECK(space->satisfiesBounds(s.get()));
  space->setKappa(s.get(), 1, 3.0);  // below section 2's minimum of 3.27
  CHECK_FALSE(space->satisfiesBounds(s.get()));
  space->enforceBounds(s.get());
  CHECK(space->kappa(s.get(), 1) == Approx(3.27));
}

TEST_CASE("interpolation is componentwise linear in kappa and length") {
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  space->setup();
  ob::ScopedState<> a(space), b(space), m(space);
  const Configuration qa{{-1.0, 3.3, -4.0}, {0.3, 0.3, 0.4}};
  const Configuration qb{{2.0, 3.7, 8.0}, {0.4, 0.44, 0.5}};
  space->setConfiguration(a.get(), qa);
  space->setConfiguration(b.get(), qb);
  for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    space->interpolate(a.get(), b.get(), t, m.get());
    const Configuration expected = interpolate(qa, qb, t);
    const Configuration got = space->configuration(m.get());
    CHECK((got.kappa - expected.kappa).norm() < 1e-12);
    CHECK((got.length - expected.length).norm() < 1e-12);
  }
}

TEST_CASE("the metric tracks backbone motion: L1 of scaled differences bounds displacement") {
  const Arm arm = loadArm("octarm");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  space->setup();
  ob::ScopedState<> a(space), b(space);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    a.random();
    b.random();
    const Configuration qa = space->configuration(a.get()), qb = space->configuration(b.get());
    double l1 = 0.0;
    for (unsigned j = 0; j < space->getDimension(); ++j) l1 += std::abs(a[j] - b[j]);
    CHECK(displacementBound(qa, qb) <= l1 * (1 + 1e-12));
    const double d = space->distance(a.get(), b.get());
    CHECK(d <= l1 + 1e-12);
    CHECK(l1 <= std::sqrt(6.0) * d + 1e-12);
    // The tip's actual displacement never exceeds the L1 bound.
    const double tip = (planarTips(qa).back().point - planarTips(qb).back().point).norm();
    CHECK(tip <= l1 + 1e-12);
  }
}

TEST_CASE("serialization round-trips a state") {
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  space->setup();
  ob::ScopedState<> a(space), b(space);
  a.random();
  std::vector<char> buffer(space->getSerializationLength());
  REQUIRE(buffer.size() == 6 * sizeof(double));
  space->serialize(buffer.data(), a.get());
  space->deserialize(b.get(), buffer.data());
  CHECK(space->equalStates(a.get(), b.get()));
}

TEST_CASE("the default projection is the arm tip in the table plane") {
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  space->setup();
  ob::ScopedState<> a(space);
  a.random();
  Eigen::VectorXd p(2);
  space->getDefaultProjection()->project(a.get(), p);
  const auto tip = planarTips(space->configuration(a.get())).back().point;
  CHECK((p - tip).norm() < 1e-15);
}

TEST_CASE("a spatial arm adds phi with shortest-angle interpolation") {
  const Arm arm = parseArm(R"(sections:
  - {kappa: [-2, 2], length: [0.2, 0.4], radius: 0.03, phi: [-3.14159265358979, 3.14159265358979]}
  - {kappa: [-2, 2], length: [0.2, 0.4], radius: 0.03, phi: [-3.14159265358979, 3.14159265358979]}
)",
                           "spatial.yaml");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  space->setup();
  CHECK(space->getDimension() == 6);
  CHECK_NOTHROW(space->sanityChecks());
  ob::ScopedState<> a(space), b(space), m(space);
  Configuration qa{{0.0, 0.0}, {0.3, 0.3}}, qb = qa;
  qa.phi[1] = 3.0;
  qb.phi[1] = -3.0;
  space->setConfiguration(a.get(), qa);
  space->setConfiguration(b.get(), qb);
  space->interpolate(a.get(), b.get(), 0.5, m.get());
  CHECK(std::abs(std::abs(space->phi(m.get(), 1)) - M_PI) < 1e-9);  // through pi, not 0
  CHECK(space->distance(a.get(), b.get()) ==
        Approx((2 * M_PI - 6.0) * space->scale(space->phiIndex(1))));
}
