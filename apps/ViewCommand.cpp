// cgrasp view: one self-contained HTML page of a planned grasp, the arm animated along
// its timed trajectory (the one `execute` wrote, or the path timed here the same way), with
// measured states as a ghost when given.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>

#include "CliSupport.h"
#include "HtmlReport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/JsonReader.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/kinematics/ConfigurationFile.h"

namespace cgrasp::cli {

namespace {
struct ViewOptions {
  std::string scene, plan, trajectory, measured, out, title;
  double period = 0.01;
  double ramp = 0.5;
};

double finiteNumber(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": expected a finite number");
  return v;
}

Eigen::Vector2d pointFrom(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2) throw InputError(where + ": expected [x, z]");
  return {finiteNumber(j[0], where + "[0]"), finiteNumber(j[1], where + "[1]")};
}

SectionVector sectionValues(const nlohmann::json& j, const std::string& where, int sections) {
  if (!j.is_array()) throw InputError(where + ": expected a list of numbers");
  if (static_cast<int>(j.size()) != sections) {
    throw InputError(where + ": expected " + std::to_string(sections) +
                     " values (one per section), got " + std::to_string(j.size()));
  }
  SectionVector v(sections);
  for (int i = 0; i < sections; ++i) {
    v[i] = finiteNumber(j[static_cast<size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
  return v;
}

/// The plan's grasp (§6: case and circles), when the file is `cgrasp plan --json` output.
void readGrasp(const nlohmann::json& plan, const std::string& path, ReportContent& content) {
  if (!plan.is_object() || !plan.contains("grasp")) return;
  const nlohmann::json& grasp = plan["grasp"];
  const std::string where = path + ": grasp";
  if (!grasp.is_object()) throw InputError(where + ": expected an object");
  if (grasp.contains("case")) {
    if (!grasp["case"].is_number_integer()) throw InputError(where + ".case: expected 1-10");
    content.grasp_case = grasp["case"].get<int>();
  }
  if (!grasp.contains("circles")) return;
  const nlohmann::json& circles = grasp["circles"];
  if (!circles.is_array()) throw InputError(where + ".circles: expected a list");
  for (size_t k = 0; k < circles.size(); ++k) {
    const std::string at = where + ".circles[" + std::to_string(k) + "]";
    const nlohmann::json& c = circles[k];
    if (!c.is_object() || !c.contains("center") || !c.contains("radius")) {
      throw InputError(at + ": expected {\"center\": [x, z], \"radius\": r}");
    }
    ObjectCircle circle;
    circle.center = pointFrom(c["center"], at + ".center");
    circle.radius = finiteNumber(c["radius"], at + ".radius");
    if (!(circle.radius > 0.0)) throw InputError(at + ".radius: expected a positive number");
    content.grasp_circles.push_back(circle);
  }
}

/// `cgrasp execute --trajectory F.json` output (hw/TrajectorySink.h).
/// Throws InputError "<where>.<key>: unknown key" for a key of `j` not in `allowed`.
void requireKnownKeys(const nlohmann::json& j, const std::string& where,
                      std::initializer_list<const char*> allowed) {
  for (const auto& item : j.items()) {
    if (std::none_of(allowed.begin(), allowed.end(),
                     [&item](const char* key) { return item.key() == key; }))
      throw InputError(where + item.key() + ": unknown key");
  }
}

void readTrajectoryJson(const std::string& path, const Arm& arm, ReportContent& content) {
  const int sections = arm.sectionCount();
  const nlohmann::json j = detail::parseJson(readInputFile(path, "trajectory file"), path);
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array()) {
    throw InputError(path + ": points: expected a list of timed setpoints");
  }
  // The keys `execute --trajectory` writes (hw/TrajectorySink.h), and nothing else.
  requireKnownKeys(j, path + ": ", {"period", "duration", "waypoint_times", "points"});
  if (j.contains("period") && !(finiteNumber(j["period"], path + ": period") > 0.0)) {
    throw InputError(path + ": period: expected seconds > 0");
  }
  const nlohmann::json& points = j["points"];
  if (points.empty()) throw InputError(path + ": points: the trajectory has no setpoints");
  double last = -INFINITY;
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string where = path + ": points[" + std::to_string(k) + "]";
    const nlohmann::json& p = points[k];
    if (!p.is_object() || !p.contains("time") || !p.contains("kappa") || !p.contains("length")) {
      throw InputError(where + ": expected {\"time\", \"kappa\", \"length\", ...}");
    }
    requireKnownKeys(p, where + ".",
                     {"time", "kappa", "length", "phi", "kappa_rate", "length_rate", "phi_rate"});
    TimedConfiguration state;
    state.time = finiteNumber(p["time"], where + ".time");
    if (state.time < last) throw InputError(where + ".time: earlier than the setpoint before");
    last = state.time;
    state.q = Configuration(sectionValues(p["kappa"], where + ".kappa", sections),
                            sectionValues(p["length"], where + ".length", sections));
    // A trajectory the arm could never have followed.
    if (const std::string why = arm.violation(state.q, 1e-9); !why.empty())
      throw InputError(where + ": " + why);
    content.trajectory.push_back(state);
  }
  // What execute writes beside the points must agree with them (and with the plan shown):
  // the viewer's timeline marks the waypoints at these times.
  auto seconds = [](double t) {
    std::ostringstream os;
    os << t << " s";
    return os.str();
  };
  if (j.contains("duration")) {
    const double duration = finiteNumber(j["duration"], path + ": duration");
    if (!(std::abs(duration - last) <= 1e-6)) {
      throw InputError(path + ": duration: " + seconds(duration) +
                       ", but the last setpoint is at " + seconds(last));
    }
  }
  if (j.contains("waypoint_times")) {
    const nlohmann::json& times = j["waypoint_times"];
    if (!times.is_array()) throw InputError(path + ": waypoint_times: expected a list");
    if (times.size() != content.path.size()) {
      throw InputError(path + ": waypoint_times: " + std::to_string(times.size()) +
                       " times for the plan's " + std::to_string(content.path.size()) +
                       " waypoints");
    }
    const double first = content.trajectory.front().time;
    for (size_t k = 0; k < times.size(); ++k) {
      const std::string where = path + ": waypoint_times[" + std::to_string(k) + "]";
      const double t = finiteNumber(times[k], where);
      if (t < first - 1e-6 || t > last + 1e-6) {
        throw InputError(where + ": " + seconds(t) + " is outside the setpoints' " +
                         seconds(first) + " to " + seconds(last));
      }
      if (!content.waypoint_times.empty() && t < content.waypoint_times.back()) {
        throw InputError(where + ": earlier than the waypoint before");
      }
      content.waypoint_times.push_back(t);
    }
  }
}

/// States as CSV in the columns `execute --csv` writes: time, kappa1, length1, ... (further
/// columns such as phi and rates are read past).
std::vector<TimedConfiguration> readStatesCsv(const std::string& path, int sections) {
  std::istringstream text(readInputFile(path, "states file"));
  std::string line;
  if (!std::getline(text, line)) throw InputError(path + ": empty, expected a header line");
  std::vector<std::string> header;
  {
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
      header.push_back(cell);
    }
  }
  auto column = [&](const std::string& name) {
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    throw InputError(path + ": header: no column " + name);
  };
  const size_t time_column = column("time");
  std::vector<size_t> kappa_columns, length_columns;
  for (int i = 1; i <= sections; ++i) {
    kappa_columns.push_back(column("kappa" + std::to_string(i)));
    length_columns.push_back(column("length" + std::to_string(i)));
  }
  std::vector<TimedConfiguration> states;
  int number = 1;
  double last = -INFINITY;
  while (std::getline(text, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    std::vector<double> values;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      const std::string at = path + ": line " + std::to_string(number) + ", column " +
                             (values.size() < header.size() ? header[values.size()] : "?");
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      while (end != nullptr && (*end == ' ' || *end == '\r')) ++end;
      if (cell.empty() || end == nullptr || *end != '\0') {
        throw InputError(at + ": expected a number, got '" + cell + "'");
      }
      if (!std::isfinite(v)) throw InputError(at + ": expected a finite number");
      values.push_back(v);
    }
    if (values.size() != header.size()) {
      throw InputError(path + ": line " + std::to_string(number) + ": expected " +
                       std::to_string(header.size()) + " values, got " +
                       std::to_string(values.size()));
    }
    TimedConfiguration state;
    state.time = values[time_column];
    if (state.time < last) {
      throw InputError(path + ": line " + std::to_string(number) +
                       ", column time: earlier than the line before");
    }
    last = state.time;
    state.q = Configuration(sections);
    for (int i = 0; i < sections; ++i) {
      state.q.kappa[i] = values[kappa_columns[static_cast<size_t>(i)]];
      state.q.length[i] = values[length_columns[static_cast<size_t>(i)]];
    }
    states.push_back(state);
  }
  if (states.empty()) throw InputError(path + ": no states after the header");
  return states;
}

std::string fixed(double value, int digits, const char* unit) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value << unit;
  return s.str();
}

int runView(const ViewOptions& o) {
  requireDistinctOutputs({{"--out", o.out}}, {{"scene", o.scene},
                                              {"plan", o.plan},
                                              {"trajectory", o.trajectory},
                                              {"measured states", o.measured}});
  ReportContent content(loadScene(o.scene));
  const Arm& arm = content.scene.arm;
  if (arm.isSpatial()) throw InputError(o.scene + ": arm: the viewer draws planar arms only");
  const int sections = arm.sectionCount();
  const std::string plan_text = readInputFile(o.plan, "plan file");
  const nlohmann::json plan = detail::parseJson(plan_text, o.plan);
  content.path = parseConfigurations(plan_text, o.plan, arm);
  if (content.path.empty()) throw InputError(o.plan + ": path: no configurations");
  for (size_t k = 0; k < content.path.size(); ++k)
    if (const std::string why = arm.violation(content.path[k], 1e-9); !why.empty())
      throw InputError(o.plan + ": path[" + std::to_string(k) + "]: " + why);
  readGrasp(plan, o.plan, content);

  if (!o.trajectory.empty()) {
    readTrajectoryJson(o.trajectory, arm, content);
  } else {
    // The same timing `execute` gives the path, from the scene's arm's rate limits.
    const Trajectory timed = TimeParameterizer(arm, o.ramp).parameterize(content.path, o.period);
    content.trajectory = timedConfigurations(timed);
    content.waypoint_times = timed.waypoint_times;
  }
  if (!o.measured.empty()) content.measured = readStatesCsv(o.measured, sections);

  content.title = o.title.empty()
                      ? "cgrasp view: " + std::filesystem::path(o.scene).filename().string()
                      : o.title;
  auto& facts = content.facts;
  facts.emplace_back("scene", o.scene);
  if (plan.is_object() && plan.contains("status") && plan["status"].is_string()) {
    facts.emplace_back("plan status", plan["status"].get<std::string>());
  }
  if (plan.is_object() && plan.contains("planner") && plan["planner"].is_string()) {
    facts.emplace_back("planner", plan["planner"].get<std::string>());
  }
  if (plan.is_object() && plan.contains("planning_time") && plan["planning_time"].is_number()) {
    facts.emplace_back("planning time", fixed(plan["planning_time"].get<double>() * 1e3, 1, " ms"));
  }
  if (content.grasp_case > 0) facts.emplace_back("grasp case", std::to_string(content.grasp_case));
  facts.emplace_back("waypoints", std::to_string(content.path.size()));
  facts.emplace_back("execution", fixed(content.trajectory.back().time, 2, " s") +
                                      (o.trajectory.empty() ? " (timed here)" : ""));
  if (!content.measured.empty()) {
    double worst = 0.0;
    for (const TimedConfiguration& m : content.measured) {
      worst = std::max(worst, sectionTipDistance(configurationAt(content.trajectory, m.time), m.q));
    }
    facts.emplace_back("measured states", std::to_string(content.measured.size()));
    facts.emplace_back("max tracking error", fixed(worst * 1e3, 1, " mm"));
  }
  writeHtmlReportFile(o.out, content);
  std::cout << "wrote " << o.out << ": " << content.trajectory.size() << " setpoints over "
            << fixed(content.trajectory.back().time, 2, " s") << '\n';
  return kSolved;
}

void addViewCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "An HTML page (one file) animating the arm along a planned, timed grasp");
  cmd->add_option("--scene", o->scene, "The scene the path was planned in")->required();
  cmd->add_option("--plan", o->plan, "`cgrasp plan --json` output (or a list of configurations)")
      ->required();
  cmd->add_option("--trajectory", o->trajectory,
                  "The timed trajectory `cgrasp execute --trajectory` wrote (default: time "
                  "the path here as execute does)");
  cmd->add_option("--measured", o->measured,
                  "States to draw as a ghost: CSV with time, kappa1, length1, ... columns");
  cmd->add_option("--out", o->out, "The HTML page to write")->required();
  cmd->add_option("--title", o->title, "The page's title");
  cmd->add_option("--period", o->period, "Without --trajectory: control period, s")
      ->check(rangeOf(1e-3, 1.0))
      ->capture_default_str();
  cmd->add_option("--ramp", o->ramp, "Without --trajectory: seconds to reach a rate limit")
      ->check(rangeOf(1e-3, 60.0))
      ->capture_default_str();
  bind(cmd, result, [o]() { return runView(*o); });
}
const CommandRegistration registration(32, addViewCommand);
}  // namespace

}  // namespace cgrasp::cli
