/// \file HtmlReport.h
/// One self-contained HTML page that shows a grasp operation from above and animates the
/// arm along its timed trajectory: `cgrasp view` and `cgrasp run --report` write it.
/// Nothing on the page is fetched; its script computes the backbone from each section's
/// curvature and length with the kinematics of CONVENTIONS.md §1.
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

/// A configuration at a time on the trajectory's clock (s from its start).
struct TimedConfiguration {
  double time = 0.0;
  Configuration q;
};

/// An outline as the detector saw it (CONVENTIONS.md §9), before any growing for planning.
struct DetectedOutline {
  std::string id;
  std::vector<Eigen::Vector2d> polygon;
  bool target = false;
};

/// Everything the page shows.
struct ReportContent {
  explicit ReportContent(Scene planning_scene) : scene(std::move(planning_scene)) {}

  Scene scene;                            ///< the arm, its start, the objects and the target
  std::vector<DetectedOutline> detected;  ///< optional: what perception saw
  int grasp_case = 0;                     ///< §4's case of the grasp reached (0: none)
  std::vector<ObjectCircle> grasp_circles;
  std::vector<Configuration> path;             ///< the planned waypoints
  std::vector<double> waypoint_times;          ///< s at which each waypoint is reached
  std::vector<TimedConfiguration> trajectory;  ///< the commanded setpoints, times ascending
  std::vector<TimedConfiguration> measured;    ///< optional: measured states, times ascending
  std::string title = "cgrasp";
  std::vector<std::pair<std::string, std::string>> facts;  ///< key/value lines for the panel
};

/// The setpoints of a timed trajectory, with their times.
std::vector<TimedConfiguration> timedConfigurations(const Trajectory& trajectory);

/// The configuration at `time` (clamped to the states' span): linear between the two
/// states around it, as the page's script takes it. `states` must not be empty.
Configuration configurationAt(const std::vector<TimedConfiguration>& states, double time);

/// Writes the page. Throws InputError when the content is inconsistent (a configuration
/// with another section count than the arm, a non-finite number, times that go back).
void writeHtmlReport(std::ostream& out, const ReportContent& content);

/// Writes the page to `path`; throws InputError naming the path when it cannot.
void writeHtmlReportFile(const std::string& path, const ReportContent& content);

}  // namespace cgrasp::cli
