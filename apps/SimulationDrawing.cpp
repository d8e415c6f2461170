#include "SimulationDrawing.h"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "SceneDrawing.h"
#include "SvgCanvas.h"
#include "cgrasp/common/InputError.h"

namespace cgrasp::cli {

namespace {

/// An object's outline at the start: its vertices, or a circle as a 48-gon.
std::vector<Eigen::Vector2d> startOutline(const SceneObject& o) {
  if (o.kind != SceneObject::Kind::Circle) return o.outline();
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 48;
    out.push_back(o.center + o.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

/// The object's prism corners (bottom ring, then top ring) where the snapshot has it:
/// each body point moves with the body's displacement and rotation since the start.
std::vector<Eigen::Vector3d> movedPrism(const SceneObject& o, const SimulationSnapshot& start,
                                        const SimulationSnapshot& now, size_t i) {
  const Eigen::Matrix3d turn = now.object_rotations[i] * start.object_rotations[i].transpose();
  std::vector<Eigen::Vector3d> out;
  for (double y : {0.0, o.height}) {
    for (const auto& v : startOutline(o)) {
      const Eigen::Vector3d x0(v.x(), y, v.y());
      out.push_back(now.object_positions[i] + turn * (x0 - start.object_positions[i]));
    }
  }
  return out;
}

void drawLinks(SvgCanvas& canvas, const Scene& scene, const SimulationSnapshot& s, bool side) {
  const int sections = scene.arm.sectionCount();
  const int n = static_cast<int>(s.arm.size() - 1) / sections;
  for (int i = 0; i < sections; ++i) {
    const double r = scene.arm.section(i).radius;
    std::vector<Eigen::Vector2d> points;
    for (int k = i * n; k <= (i + 1) * n; ++k) {
      const Eigen::Vector3d& v = s.arm[static_cast<size_t>(k)];
      // Side view: the tube's axis runs its radius above the stage.
      points.push_back(side ? Eigen::Vector2d(v.x(), v.y() + r) : Eigen::Vector2d(v.x(), v.z()));
    }
    SvgStyle tube;
    tube.stroke = sectionColour(i);
    tube.opacity = 0.25;
    tube.width = canvas.pixels(2.0 * r);
    canvas.polyline(points, tube);
    SvgStyle line;
    line.stroke = sectionColour(i);
    line.width = 1.5;
    canvas.polyline(points, line);
  }
}

void drawTopView(SvgCanvas& canvas, const Scene& scene, const SimulationSnapshot& start,
                 const SimulationSnapshot& now) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const bool target = o.id == scene.target;
    const auto prism = movedPrism(o, start, now, i);
    std::vector<Eigen::Vector2d> top;
    for (size_t k = prism.size() / 2; k < prism.size(); ++k)
      top.push_back({prism[k].x(), prism[k].z()});
    SvgStyle style;
    style.stroke = target ? "#d9822b" : "#555555";
    style.fill = target ? "#f7d9b5" : "#d0d0d0";
    canvas.polygon(top, style);
    canvas.label(top.front(), o.id, style.stroke);
  }
  drawLinks(canvas, scene, now, false);
}

void drawSideView(SvgCanvas& canvas, const Scene& scene, const SimulationSnapshot& start,
                  const SimulationSnapshot& now) {
  SvgStyle table;
  table.stroke = "#8c6d46";
  table.width = 2.0;
  canvas.polyline({{-2.0, 0.0}, {2.0, 0.0}}, table);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const bool target = o.id == scene.target;
    const auto prism = movedPrism(o, start, now, i);
    const size_t ring = prism.size() / 2;
    SvgStyle edge;
    edge.stroke = target ? "#d9822b" : "#555555";
    edge.width = 1.0;
    for (size_t k = 0; k < ring; ++k) {
      const size_t next = (k + 1) % ring;
      canvas.polyline({{prism[k].x(), prism[k].y()}, {prism[next].x(), prism[next].y()}}, edge);
      canvas.polyline({{prism[ring + k].x(), prism[ring + k].y()},
                       {prism[ring + next].x(), prism[ring + next].y()}},
                      edge);
      if (k % std::max<size_t>(1, ring / 8) == 0) {
        canvas.polyline({{prism[k].x(), prism[k].y()}, {prism[ring + k].x(), prism[ring + k].y()}},
                        edge);
      }
    }
  }
  drawLinks(canvas, scene, now, true);
}

}  // namespace

void writeSimulationSvg(const Scene& scene, const SimulationResult& result,
                        const std::string& path) {
  const auto& shots = result.snapshots;
  if (shots.empty()) throw InputError(path + ": nothing was simulated to draw");
  std::vector<Eigen::Vector2d> points;
  for (const auto& s : shots) {
    for (const auto& v : s.arm) points.push_back({v.x(), v.z()});
  }
  const auto [centre, half] = sceneWindow(scene, points);
  double x_lo = 1e9, x_hi = -1e9, top = 0.0;
  for (const auto& s : shots) {
    for (const auto& v : s.arm) {
      x_lo = std::min(x_lo, v.x());
      x_hi = std::max(x_hi, v.x());
      top = std::max(top, v.y());
    }
  }
  for (const auto& o : scene.objects) {
    const auto b = o.bounds();
    x_lo = std::min(x_lo, b.first.x());
    x_hi = std::max(x_hi, b.second.x());
    top = std::max(top, o.height);
  }
  const double side_half = 0.5 * std::max(x_hi - x_lo, top) + 0.1;
  const Eigen::Vector2d side_centre(0.5 * (x_lo + x_hi), side_half - 0.05);
  SvgCanvas canvas(static_cast<int>(shots.size()), 2, 300.0);
  for (size_t c = 0; c < shots.size(); ++c) {
    std::ostringstream title;
    title.setf(std::ios::fixed);
    title.precision(1);
    title << shots[c].label << ", t = " << shots[c].time << " s";
    canvas.beginPanel(static_cast<int>(c), centre, half, title.str() + ", from above");
    drawTopView(canvas, scene, shots.front(), shots[c]);
    canvas.beginPanel(static_cast<int>(shots.size() + c), side_centre, side_half,
                      "from the side (x, height)");
    drawSideView(canvas, scene, shots.front(), shots[c]);
  }
  canvas.save(path);
}

void writeSimulationPlot(const SimulationResult& result, const SimulationOptions& options,
                         const std::string& path) {
  nlohmann::json data = nlohmann::json::object();
  for (const auto& s : result.samples) {
    data["t"].push_back(s.time);
    data["stage"].push_back(s.stage * 1e3);
    data["rise"].push_back(s.rise * 1e3);
    data["slip"].push_back(s.slip * 1e3);
    data["grip"].push_back(s.grip_force);
  }
  nlohmann::json marks = nlohmann::json::array();
  for (const auto& shot : result.snapshots) marks.push_back({shot.label, shot.time});
  std::ostringstream script;
  script << "import json, sys\nimport matplotlib\nmatplotlib.use('Agg')\n"
         << "import matplotlib.pyplot as plt\n"
         << "d = json.loads(" << nlohmann::json(data.dump()).dump() << ")\n"
         << "marks = json.loads(" << nlohmann::json(marks.dump()).dump() << ")\n"
         << "lift = " << options.lift * 1e3 << "\n"
         << "fig, ax = plt.subplots(3, 1, sharex=True, figsize=(8, 7))\n"
         << "ax[0].plot(d['t'], d['stage'], color='gray', label='stage')\n"
         << "ax[0].plot(d['t'], d['rise'], color='C1', label='target rise')\n"
         << "ax[0].axhline(0.8 * lift, color='C1', ls=':', label='80 % of the lift')\n"
         << "ax[0].set_ylabel('height, mm')\nax[0].legend(loc='upper left')\n"
         << "ax[1].plot(d['t'], d['slip'], color='C3')\nax[1].set_ylabel('slip, mm')\n"
         << "ax[2].plot(d['t'], d['grip'], color='C2')\n"
         << "ax[2].set_ylabel('grip force, N')\nax[2].set_xlabel('time, s')\n"
         << "for a in ax:\n"
         << "    for label, t in marks:\n"
         << "        a.axvline(t, color='k', lw=0.5, ls='--')\n"
         << "for label, t in marks:\n"
         << "    ax[0].annotate(label, (t, ax[0].get_ylim()[1]), fontsize=8, rotation=90,\n"
         << "                   va='top', ha='right')\n"
         << "fig.suptitle('" << (result.lifted ? "lifted" : "not lifted") << "')\n"
         << "fig.tight_layout()\nfig.savefig(sys.argv[1], dpi=100)\n";
  // The path goes to python as an argument, quoted for the shell.
  std::string quoted = "'";
  for (char c : path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  // Debian's own python3 has Debian's matplotlib; a python3 earlier on PATH may not.
  const std::string interpreter =
      access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  FILE* python = popen((interpreter + " - " + quoted + " 2>/dev/null").c_str(), "w");
  if (!python) throw InputError(path + ": cannot run python3 to plot");
  const std::string text = script.str();
  std::fwrite(text.data(), 1, text.size(), python);
  if (pclose(python) != 0) {
    throw InputError(path +
                     ": plotting failed (python3 with matplotlib is needed, and the "
                     "file must be writable)");
  }
}

}  // namespace cgrasp::cli
