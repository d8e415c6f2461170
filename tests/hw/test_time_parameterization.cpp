#include <catch2/catch.hpp>

#include <limits>
#include "cgrasp/common/InputError.h"

#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
const std::vector<Configuration> kPath = {{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}},
                                          {{1.0, 3.6, 4.0}, {0.35, 0.35, 0.45}},
                                          {{1.2, 3.7, 7.5}, {0.36, 0.40, 0.50}},
                                          {{1.2, 3.7, 7.5}, {0.36, 0.40, 0.50}}};
}

TEST_CASE("a trajectory of more than kMaxSetpoints setpoints is refused, not sampled") {
  const Arm arm = loadArm("octarm");
  const TimeParameterizer timer(arm, 0.5);
  double total = 0.0;
  for (size_t k = 0; k + 1 < kPath.size(); ++k)
    total += timer.segmentDuration(kPath[k], kPath[k + 1]);
  // Just inside the cap it samples; a period that would need more setpoints is an error.
  const double inside = 1.01 * total / static_cast<double>(kMaxSetpoints);
  CHECK(timer.parameterize(kPath, inside).points.size() <= kMaxSetpoints + 2);
  CHECK_THROWS_WITH(timer.parameterize(kPath, 0.99 * total / static_cast<double>(kMaxSetpoints)),
                    Catch::Matchers::Contains("setpoints") && Catch::Matchers::Contains("period"));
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

namespace {
// A planned grasp of a generated scene: section 1 sweeps 2.5 1/m at its rate limit, which
// moves a tip up to 0.29 m/s.
const std::vector<Configuration> kSweep = {{{-1.866, 3.481, -2.328}, {0.411, 0.301, 0.491}},
                                           {{0.683, 3.345, 5.7}, {0.349, 0.434, 0.409}}};

double fastestTip(const Trajectory& t) {
  double fastest = 0.0;
  for (size_t k = 1; k < t.points.size(); ++k) {
    const double dt = t.points[k].time - t.points[k - 1].time;
    if (!(dt > 0.0)) continue;
    fastest = std::max(fastest, sectionTipDistance(t.points[k - 1].q, t.points[k].q) / dt);
  }
  return fastest;
}
}  // namespace

TEST_CASE("the section tips move slowly enough for a lagging arm to stay within tracking") {
  const Arm arm = loadArm("octarm");
  const TimeParameterizer timer(arm, 0.5);
  // Half the 5 cm limit per the sections' lag (time constant 0.2 s, no dead time).
  CHECK(timer.tipSpeedLimit() == Approx(0.5 * 0.05 / 0.2));
  for (const auto& path : {kPath, kSweep}) {
    CHECK(fastestTip(timer.parameterize(path, 0.01)) <= timer.tipSpeedLimit() * 1.01);
  }
  // Timed by the rates alone, the sweep leaves the simulated arm more than 5 cm behind for
  // half a second, and the follower stops it; bounded, the arm trails by half the limit.
  const TimeParameterizer rates(arm, 0.5, std::numeric_limits<double>::infinity());
  auto follow = [&](const Trajectory& t) {
    SimulatedArm sim(arm, kSweep.front());
    SimulatedClock clock;
    return TrajectoryFollower(sim, clock).follow(t);
  };
  const FollowReport rushed = follow(rates.parameterize(kSweep, 0.01));
  CHECK(rushed.outcome == FollowOutcome::kTrackingError);
  const FollowReport bounded = follow(timer.parameterize(kSweep, 0.01));
  CHECK(bounded.reached());
  CHECK(bounded.max_tracking_error < 0.6 * kDefaultTrackingLimit);
  // A dead time adds to the lag: the bound halves when it doubles the lag.
  std::vector<SectionSpec> late = arm.sections();
  late[1].dead_time = 0.2;
  CHECK(TimeParameterizer(Arm("late", late)).tipSpeedLimit() ==
        Approx(0.5 * timer.tipSpeedLimit()));
  CHECK_THROWS_AS(TimeParameterizer(arm, 0.5, 0.0), InputError);
  CHECK_THROWS_AS(TimeParameterizer(arm, 0.5, std::nan("")), InputError);
}

TEST_CASE("a trajectory too long to send names the variable whose rate makes it so") {
  const Arm arm = parseArm(R"(sections:
  - {kappa: [-1, 2], length: [0.2, 0.4], radius: 0.03}
  - {kappa: [0, 4], length: [0.2, 0.4], radius: 0.02, length_rate: 1e-6}
)",
                           "slow.yaml");
  const TimeParameterizer timer(arm, 0.5);
  const std::vector<Configuration> path = {Configuration({0.0, 1.0}, {0.3, 0.3}),
                                           Configuration({0.5, 1.5}, {0.3, 0.3}),
                                           Configuration({0.5, 1.5}, {0.35, 0.38})};
  // Segment 1: length[1] moves 0.08 m at 1e-6 m/s, about 8e4 s: 8e6 setpoints at 10 ms.
  CHECK_THROWS_WITH(timer.parameterize(path, 0.01),
                    Catch::Matchers::Contains("segment 1: length[1] moves by 0.08") &&
                        Catch::Matchers::Contains("at a rate of 1e-06") &&
                        Catch::Matchers::Contains("setpoints"));
  // Below the arm file's floor, a rate is refused where it is written.
  CHECK_THROWS_WITH(parseArm("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03, "
                             "kappa_rate: 1e-9}\n",
                             "slow.yaml"),
                    Catch::Matchers::Contains("slow.yaml: sections[0].kappa_rate: must be in"));
}
