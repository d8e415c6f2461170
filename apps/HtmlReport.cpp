#include "HtmlReport.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "SvgCanvas.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/viewer_assets.h"

namespace cgrasp::cli {

namespace {
nlohmann::json point(const Eigen::Vector2d& p, const std::string& what) {
  if (!p.allFinite()) throw InputError("report: " + what + ": non-finite coordinate");
  return nlohmann::json::array({p.x(), p.y()});
}

nlohmann::json configuration(const Configuration& q, int sections, const std::string& what) {
  if (q.sections() != sections) {
    throw InputError("report: " + what + ": " + std::to_string(q.sections()) +
                     " sections, the arm has " + std::to_string(sections));
  }
  if (!q.kappa.allFinite() || !q.length.allFinite()) {
    throw InputError("report: " + what + ": non-finite curvature or length");
  }
  // The page draws the table plane; a spatial configuration would be drawn wrongly.
  if (q.phi.size() != 0 && !q.phi.isZero(0.0)) {
    throw InputError("report: " + what + ": phi is not 0: the viewer draws planar arms only");
  }
  nlohmann::json kappa = nlohmann::json::array(), length = nlohmann::json::array();
  for (int i = 0; i < sections; ++i) {
    kappa.push_back(q.kappa[i]);
    length.push_back(q.length[i]);
  }
  return {{"kappa", kappa}, {"length", length}};
}

nlohmann::json series(const std::vector<TimedConfiguration>& states, int sections,
                      const std::string& what) {
  nlohmann::json out = nlohmann::json::array();
  double last = -INFINITY;
  for (size_t k = 0; k < states.size(); ++k) {
    const std::string where = what + "[" + std::to_string(k) + "]";
    if (!std::isfinite(states[k].time) || states[k].time < last) {
      throw InputError("report: " + where + ".time: expected finite times in ascending order");
    }
    last = states[k].time;
    nlohmann::json j = configuration(states[k].q, sections, where);
    j["time"] = states[k].time;
    out.push_back(j);
  }
  return out;
}

nlohmann::json pageData(const ReportContent& c) {
  const Scene& scene = c.scene;
  const int n = scene.arm.sectionCount();
  nlohmann::json sections = nlohmann::json::array();
  for (int i = 0; i < n; ++i) sections.push_back({{"radius", scene.arm.section(i).radius}});
  nlohmann::json objects = nlohmann::json::array();
  for (const SceneObject& o : scene.objects) {
    nlohmann::json j = {{"id", o.id}, {"target", o.id == scene.target}};
    if (o.kind == SceneObject::Kind::Circle) {
      j["circle"] = {{"center", point(o.center, "objects." + o.id)}, {"radius", o.radius}};
    } else {
      nlohmann::json polygon = nlohmann::json::array();
      for (const auto& v : o.outline()) polygon.push_back(point(v, "objects." + o.id));
      j["polygon"] = polygon;
    }
    objects.push_back(j);
  }
  nlohmann::json detected = nlohmann::json::array();
  for (const DetectedOutline& d : c.detected) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const auto& v : d.polygon) polygon.push_back(point(v, "detected." + d.id));
    detected.push_back({{"id", d.id}, {"target", d.target}, {"polygon", polygon}});
  }
  nlohmann::json grasp = nullptr;
  if (!c.grasp_circles.empty()) {
    nlohmann::json circles = nlohmann::json::array();
    for (const ObjectCircle& circle : c.grasp_circles) {
      if (!(circle.radius > 0.0) || !std::isfinite(circle.radius)) {
        throw InputError("report: grasp circle radius: expected a positive number");
      }
      circles.push_back(
          {{"center", point(circle.center, "grasp circle")}, {"radius", circle.radius}});
    }
    grasp = {{"case", c.grasp_case}, {"circles", circles}};
  }
  nlohmann::json path = nlohmann::json::array();
  for (size_t k = 0; k < c.path.size(); ++k) {
    path.push_back(configuration(c.path[k], n, "path[" + std::to_string(k) + "]"));
  }
  nlohmann::json facts = nlohmann::json::array();
  for (const auto& [key, value] : c.facts) facts.push_back({key, value});
  return {{"title", c.title},
          {"facts", facts},
          {"arm", {{"name", scene.arm.name()}, {"sections", sections}}},
          {"start", configuration(scene.start, n, "scene start")},
          {"target", scene.target},
          {"objects", objects},
          {"detected", detected},
          {"grasp", grasp},
          {"path", path},
          {"waypoint_times", c.waypoint_times},
          {"trajectory", series(c.trajectory, n, "trajectory")},
          {"measured", series(c.measured, n, "measured")}};
}

/// JSON safe inside a <script> element: "</" would end it whatever the JSON means.
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (size_t k = 0; k < json.size(); ++k) {
    out += json[k];
    if (json[k] == '<' && k + 1 < json.size() && json[k + 1] == '/') out += '\\';
  }
  return out;
}
}  // namespace

Configuration configurationAt(const std::vector<TimedConfiguration>& states, double time) {
  if (states.empty()) throw InputError("report: no states to take a configuration from");
  if (time <= states.front().time) return states.front().q;
  if (time >= states.back().time) return states.back().q;
  const auto after =
      std::upper_bound(states.begin(), states.end(), time,
                       [](double t, const TimedConfiguration& s) { return t < s.time; });
  const TimedConfiguration& b = *after;
  const TimedConfiguration& a = *(after - 1);
  const double span = b.time - a.time;
  const double u = span > 0.0 ? (time - a.time) / span : 0.0;
  Configuration q = a.q;
  q.kappa += u * (b.q.kappa - a.q.kappa);
  q.length += u * (b.q.length - a.q.length);
  q.phi += u * (b.q.phi - a.q.phi);
  return q;
}

std::vector<TimedConfiguration> timedConfigurations(const Trajectory& trajectory) {
  std::vector<TimedConfiguration> out;
  out.reserve(trajectory.points.size());
  for (const TrajectoryPoint& p : trajectory.points) out.push_back({p.time, p.q});
  return out;
}

void writeHtmlReport(std::ostream& out, const ReportContent& content) {
  // Built first: a bad number throws before any of the page is written.
  // Ids come from user files: bytes that are not UTF-8 are replaced, not an exception.
  const std::string data =
      scriptSafe(pageData(content).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << xmlEscape(content.title) << "</title>\n<style>\n"
      << kViewerStyle << "</style>\n</head>\n<body>\n"
      << R"(<main id="app">
<div id="stage"><canvas id="view"></canvas></div>
<aside id="panel">
<h1 id="title"></h1>
<dl id="facts"></dl>
<div class="controls"><button id="play" type="button">&#9654; Play</button>
<select id="speed" title="playback speed"><option value="0.5">0.5&times;</option><option value="1" selected>1&times;</option><option value="2">2&times;</option><option value="5">5&times;</option><option value="10">10&times;</option></select>
<span id="clock"></span></div>
<div class="slider"><input type="range" id="time" min="0" max="1" step="0.0001" value="0" aria-label="time"><div id="marks"></div></div>
<h2>Configuration</h2>
<table><thead id="config-head"><tr><th>section</th><th>&kappa; (1/m)</th><th>s (m)</th></tr></thead><tbody id="config-body"></tbody></table>
<h2>Legend</h2>
<ul id="legend"></ul>
<p class="note">The table from above: x to the right, z up; the arm leaves its base along +z. Drag the slider, or press space to play. Ticks under the slider mark the path's waypoints.</p>
</aside>
</main>
<pre id="probe" hidden></pre>
<script type="application/json" id="cgrasp-data">)"
      << data << "</script>\n<script>\n"
      << kViewerScript << "</script>\n</body>\n</html>\n";
}

void writeHtmlReportFile(const std::string& path, const ReportContent& content) {
  // Rendered first, so that bad content leaves no half-written page behind.
  std::ostringstream page;
  writeHtmlReport(page, content);
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the report");
  out << page.str();
  out.close();
  if (!out) throw InputError(path + ": cannot write the report");
}

}  // namespace cgrasp::cli
