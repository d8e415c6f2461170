#include <catch2/catch.hpp>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
const std::vector<Configuration> kPath = {{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}},
                                          {{1.0, 3.6, 4.0}, {0.35, 0.35, 0.45}},
                                          {{1.2, 3.7, 7.5}, {0.36, 0.40, 0.50}},
                                          {{1.2, 3.7, 7.5}, {0.36, 0.40, 0.50}}};
}

TEST_CASE("a single-variable move takes the analytic trapezoid time") {
  const Arm arm = loadArm("octarm");
  const TimeParameterizer timer(arm, 0.5);  // section 3: 1 1/(m s), 2 1/(m s^2)
  Configuration a{{0.0, 3.5, 0.0}, {0.3, 0.3, 0.4}}, b = a;
  b.kappa[2] = 4.0;  // cruise reached: T = d/v + v/a = 4 + 0.5
  CHECK(timer.segmentDuration(a, b) == Approx(4.5));
  b.kappa[2] = 0.2;  // never reaches the rate: T = 2 sqrt(d/a)
  CHECK(timer.segmentDuration(a, b) == Approx(2.0 * std::sqrt(0.2 / 2.0)));
  CHECK(timer.segmentDuration(a, a) == 0.0);
}

TEST_CASE("setpoints stay on the straight segments, within every limit, ending at rest") {
  const Arm arm = loadArm("octarm");
  const TimeParameterizer timer(arm, 0.5);
  const double period = 0.01;
  const Trajectory traj = timer.parameterize(kPath, period);
  REQUIRE(traj.waypoint_times.size() == kPath.size());
  CHECK(traj.waypoint_times.back() == Approx(traj.points.back().time));
  CHECK((traj.points.back().q.kappa - kPath.back().kappa).norm() < 1e-12);
  CHECK(traj.points.back().rate.kappa.norm() == 0.0);
  size_t segment = 0;
  for (size_t k = 0; k < traj.points.size(); ++k) {
    const TrajectoryPoint& p = traj.points[k];
    while (segment + 2 < kPath.size() && p.time > traj.waypoint_times[segment + 1]) ++segment;
    const Configuration& a = kPath[segment];
    const Configuration& b = kPath[segment + 1];
    // On the segment: the progress read off one variable predicts all the others.
    const double u = (p.q.length[1] - a.length[1]) / (b.length[1] - a.length[1]);
    const Configuration expected = interpolate(a, b, u);
    CHECK((p.q.kappa - expected.kappa).norm() < 1e-9);
    CHECK((p.q.length - expected.length).norm() < 1e-9);
    for (int i = 0; i < 3; ++i) {
      const auto& lim = timer.limits()[static_cast<size_t>(i)];
      CHECK(std::abs(p.rate.kappa[i]) <= lim.kappa_rate * (1 + 1e-9));
      CHECK(std::abs(p.rate.length[i]) <= lim.length_rate * (1 + 1e-9));
      if (k > 0) {
        const auto& prev = traj.points[k - 1];
        const double dt = p.time - prev.time;
        if (dt > 0) {
          CHECK(std::abs(p.rate.kappa[i] - prev.rate.kappa[i]) / dt <=
                lim.kappa_acceleration * (1 + 1e-6));
        }
      }
    }
  }
}

TEST_CASE("an arm file without rate keys is timed with the documented defaults") {
  const Arm bare =
      parseArm("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03}\n", "bare.yaml");
  const TimeParameterizer timer(bare, 0.5);
  // 0.5 of curvature at the default 0.5 /(m s), accelerating for 0.5 s: T = d/v + ramp.
  CHECK(timer.segmentDuration({{0.0}, {0.3}}, {{0.5}, {0.3}}) == Approx(0.5 / 0.5 + 0.5));
  CHECK(timer.limits()[0].kappa_rate == kDefaultKappaRate);
  CHECK(timer.limits()[0].phi_rate == kDefaultPhiRate);
}

TEST_CASE("timing needs a path and a sane period") {
  const TimeParameterizer timer(loadArm("octarm"));
  CHECK_THROWS_AS(timer.parameterize({}, 0.01), InputError);
  CHECK_THROWS_AS(timer.parameterize(kPath, 0.0), InputError);
  CHECK_THROWS_AS(TimeParameterizer(loadArm("octarm"), 0.0), InputError);
  CHECK(timer.parameterize({kPath[0]}, 0.01).points.size() == 1);
}

TEST_CASE("the pre-send check names the waypoint or setpoint and the variable") {
  const Arm arm = loadArm("octarm");
  const TimeParameterizer timer(arm);
  const Trajectory good = timer.parameterize(kPath, 0.01);
  CHECK_NOTHROW(checkTrajectory(arm, kPath, good));
  std::vector<Configuration> out = kPath;
  out[2].length[1] = 0.5;  // section 2 is at most 0.44 m
  CHECK_THROWS_WITH(checkTrajectory(arm, out, good),
                    Catch::Contains("waypoint 2") && Catch::Contains("length[1]"));
  // The same path timed for an arm twice as fast breaks this arm's kappa rates.
  std::vector<SectionSpec> fast = arm.sections();
  for (auto& s : fast) s.kappa_rate *= 2.0;
  const Trajectory rushed = TimeParameterizer(Arm("fast", fast)).parameterize(kPath, 0.01);
  CHECK_THROWS_WITH(checkTrajectory(arm, kPath, rushed),
                    Catch::Contains("setpoint") && Catch::Contains("kappa["));
}
