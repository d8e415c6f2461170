#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "support/TempFiles.h"

using namespace cgrasp;

namespace {
Trajectory sampleTrajectory() {
  const TimeParameterizer timer(loadArm("octarm"));
  return timer.parameterize(
      {{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}}, {{0.5, 3.6, 1.0}, {0.31, 0.30, 0.40}}}, 0.05);
}

/// A file name no parallel test shares.
std::string uniqueName(const std::string& stem) {
  return stem + "_" + std::to_string(::getpid()) + "_" +
         std::to_string(reinterpret_cast<uintptr_t>(&stem) & 0xFFFFu);
}
}  // namespace

TEST_CASE("the CSV writer writes one row per setpoint, phi and every rate included") {
  const Trajectory traj = sampleTrajectory();
  const std::string path = uniqueName("test_trajectory") + ".csv";
  cgrasp::test::removeAtExit(path);
  writeTrajectoryCsv(traj, path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  CHECK(header ==
        "time,kappa1,length1,phi1,kappa2,length2,phi2,kappa3,length3,phi3,"
        "kappa_rate1,length_rate1,phi_rate1,kappa_rate2,length_rate2,phi_rate2,"
        "kappa_rate3,length_rate3,phi_rate3");
  size_t rows = 0;
  double last_time = -1;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::vector<double> values;
    for (std::string cell; std::getline(cells, cell, ',');) values.push_back(std::stod(cell));
    REQUIRE(values.size() == 19);
    CHECK(values[0] > last_time);
    CHECK(values[7] == Approx(traj.points[rows].q.kappa[2]));
    CHECK(values[1 + 9 + 6] == Approx(traj.points[rows].rate.kappa[2]));
    last_time = values[0];
    ++rows;
  }
  CHECK(rows == traj.points.size());
  std::remove(path.c_str());
  CHECK_THROWS_AS(writeTrajectoryCsv(traj, "/nonexistent/dir/x.csv"), InputError);
}

TEST_CASE("the JSON writer writes the same trajectory") {
  const Trajectory traj = sampleTrajectory();
  const std::string path = uniqueName("test_trajectory") + ".json";
  cgrasp::test::removeAtExit(path);
  writeTrajectoryJson(traj, path);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["period"].get<double>() == 0.05);
  CHECK(j["duration"].get<double>() == Approx(traj.duration()));
  REQUIRE(j["points"].size() == traj.points.size());
  const auto& last = j["points"].back();
  CHECK(last["time"].get<double>() == Approx(traj.points.back().time));
  CHECK(last["kappa"][2].get<double>() == Approx(1.0));
  CHECK(last["phi"].size() == 3);
  CHECK(last["length_rate"][0].get<double>() == 0.0);
  std::remove(path.c_str());
  CHECK_THROWS_AS(writeTrajectoryJson(traj, "/nonexistent/dir/x.json"), InputError);
}
