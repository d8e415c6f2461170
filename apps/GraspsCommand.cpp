// cgrasp grasps: grasping configurations for object circles or an object polygon
// (CONVENTIONS.md §5; paper Secs. III-V and the appendix), as JSON and as a figure.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "ArmDrawing.h"
#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

namespace {
constexpr int kMaxPerCase = 1000;
constexpr int kMaxGrid = 64;

struct GraspsOptions {
  std::string arm = "octarm";
  std::vector<double> circles;  // 3 values per --circle
  std::vector<double> polygon;  // x z pairs
  double wrap = 1.0;
  double friction = kDefaultObjectFriction;
  double squeeze = 0.0;
  int per_case = 8;
  int grid = GraspOptions{}.family_grid;
  std::string svg;
  bool json = false;
};

struct CaseOutput {
  const CaseReport* report;
  std::vector<GraspConfiguration> configurations;
  std::vector<GraspQuality> ratings;  // one per configuration
};

nlohmann::json circleJson(const ObjectCircle& c) {
  return {{"center", toJson(c.center)}, {"radius", c.radius}};
}

nlohmann::json configurationJson(const GraspConfiguration& g, const GraspQuality& quality) {
  nlohmann::json kappa = nlohmann::json::array(), length = nlohmann::json::array();
  for (int i = 0; i < g.q.sections(); ++i) {
    kappa.push_back(g.q.kappa[i]);
    length.push_back(g.q.length[i]);
  }
  nlohmann::json points = nlohmann::json::array(), tangents = nlohmann::json::array();
  for (const auto& p : g.points) points.push_back(toJson(p));
  for (int i = 0; i < g.tangent_count; ++i)
    tangents.push_back(toJson(g.tangent_points[static_cast<size_t>(i)]));
  nlohmann::json j = {{"kappa", kappa},
                      {"length", length},
                      {"points", points},
                      {"tangent_points", tangents},
                      {"wrap_direction", g.wrap_direction > 0 ? "counter-clockwise" : "clockwise"}};
  if (g.pair >= 0) j["pair"] = g.pair;
  j["force_closure"] = quality.force_closure;
  j["quality"] = quality.quality;
  return j;
}

std::vector<Eigen::Vector2d> polygonFrom(const std::vector<double>& v) {
  if (v.size() % 2 != 0) {
    throw InputError("--polygon: expected x z pairs, got " + std::to_string(v.size()) + " values");
  }
  std::vector<Eigen::Vector2d> p;
  for (size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
  return p;
}

std::vector<Eigen::Vector2d> circlePoints(const ObjectCircle& c) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k <= 96; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 96;
    pts.push_back(c.center + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return pts;
}

void drawFigure(const std::string& path, const Arm& arm, const GraspSet& set,
                const std::vector<TangentPair>& pairs, const std::vector<Eigen::Vector2d>& polygon,
                const std::vector<CaseOutput>& cases) {
  // One window for every panel so the panels compare like the paper's figures.
  Eigen::Vector2d lo(-0.05, -0.05), hi(0.05, 0.05);
  auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& c : set.circles) {
    grow(c.center - Eigen::Vector2d::Constant(c.radius));
    grow(c.center + Eigen::Vector2d::Constant(c.radius));
  }
  for (const auto& c : cases) {
    for (const auto& g : c.configurations) {
      for (const auto& p : planarBackbone(g.q, 12)) grow(p.point);
    }
  }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double half = 0.55 * (hi - lo).maxCoeff() + 0.02;
  const int n = static_cast<int>(cases.size());
  const int columns = n > 6 ? 5 : (n > 4 ? 3 : 2);
  const int rows = (n + columns - 1) / columns;
  SvgCanvas canvas(columns, rows, 300.0);
  for (int i = 0; i < n; ++i) {
    const CaseOutput& c = cases[static_cast<size_t>(i)];
    const std::string title =
        "case " + std::to_string(c.report->grasp_case) +
        (c.report->feasible ? ": " + std::to_string(c.configurations.size()) + " shown"
                            : ": infeasible");
    canvas.beginPanel(i, centre, half, title);
    if (polygon.size() >= 3) {
      SvgStyle object;
      object.stroke = "#555555";
      object.fill = "#d9d9d9";
      object.width = 1.0;
      canvas.polygon(polygon, object);
    }
    // The circles this case wraps: cir for 1-6; for 7-10 the pairs its solutions use.
    SvgStyle cir;
    cir.stroke = "#1f77b4";
    cir.width = 1.0;
    cir.dashed = true;
    if (c.report->grasp_case <= 6) {
      canvas.circle(set.circles.front().center, set.circles.front().radius, cir);
    } else if (pairs.empty()) {
      for (const auto& o : set.circles) canvas.circle(o.center, o.radius, cir);
    } else {
      canvas.circle(pairs.front().cir1.center, pairs.front().cir1.radius, cir);
      std::vector<int> shown;
      for (const auto& g : c.configurations) {
        if (g.pair >= 0 && std::find(shown.begin(), shown.end(), g.pair) == shown.end())
          shown.push_back(g.pair);
      }
      if (shown.empty()) shown.push_back(0);
      for (int p : shown) {
        const ObjectCircle& o = pairs[static_cast<size_t>(p)].cir2;
        canvas.circle(o.center, o.radius, cir);
      }
    }
    for (size_t k = c.configurations.size(); k-- > 0;) {
      const GraspConfiguration& g = c.configurations[k];
      if (k == 0) {
        // The section circles C1, C2 of the first solution, as in the paper's figures.
        PlanarPose base;
        for (int s = 0; s < 2; ++s) {
          const double kappa = g.q.kappa[s];
          if (std::abs(kappa) * half > 1.0) {
            const SectionCircle sc = sectionCircle(base, kappa);
            SvgStyle faint;
            faint.stroke = sectionColour(s);
            faint.width = 0.7;
            faint.opacity = 0.35;
            faint.dashed = true;
            canvas.polyline(circlePoints({sc.center, sc.radius()}), faint);
          }
          base = advance(base, kappa, g.q.length[s]);
        }
      }
      drawArm(canvas, arm, g.q, k == 0 ? 1.0 : 0.3);
      if (k == 0) {
        for (int t = 0; t < g.tangent_count; ++t)
          canvas.dot(g.tangent_points[static_cast<size_t>(t)], 3.0, "#1f77b4");
      }
    }
    if (!c.report->feasible) {
      // The reason, broken into short lines under the title.
      std::string reason = c.report->reason;
      canvas.dot(Eigen::Vector2d::Zero(), 3.5, "black");  // the arm's base
      double y = centre.y() - half * 0.62;
      while (!reason.empty() && y > centre.y() - half) {
        size_t cut = reason.size() <= 46 ? reason.size() : reason.rfind(' ', 46);
        if (cut == std::string::npos || cut == 0) cut = std::min<size_t>(46, reason.size());
        canvas.label({centre.x() - 0.95 * half, y}, reason.substr(0, cut), "#7f7f7f");
        reason = reason.substr(std::min(reason.size(), cut + 1));
        y -= half * 0.08;
      }
    }
  }
  canvas.save(path);
}

int runGrasps(const GraspsOptions& o) {
  requireFinite(o.circles, "--circle");
  requireFinite(o.polygon, "--polygon");
  requireFinite({o.wrap}, "--wrap");
  if (o.circles.empty() == o.polygon.empty()) {
    throw InputError("grasps: give one or two --circle X Z R, or --polygon x1 z1 x2 z2 ...");
  }
  if (o.circles.size() > 6) throw InputError("--circle: at most two circles (cir1 then cir2)");
  if (o.circles.size() % 3 != 0) {
    throw InputError("--circle: expected X Z R for each circle, got " +
                     std::to_string(o.circles.size()) + " values");
  }
  // Bounded so that a typo cannot ask for billions of configurations or cells.
  if (o.per_case < 1 || o.per_case > kMaxPerCase) {
    throw InputError("--per-case: must be in [1, " + std::to_string(kMaxPerCase) + "], got " +
                     std::to_string(o.per_case));
  }
  requireFinite({o.friction}, "--friction");
  if (o.friction < 0.0) throw InputError("--friction: must be >= 0");
  const Arm arm = loadArm(o.arm);
  validateSqueeze(o.squeeze, arm, "--squeeze");  // the scene file's rule
  GraspOptions options;
  options.wrap = o.wrap;
  options.family_grid = o.grid;
  GraspSet set;
  std::vector<TangentPair> pairs;
  std::vector<Eigen::Vector2d> polygon;
  if (!o.polygon.empty()) {
    polygon = polygonFrom(o.polygon);
    validatePolygon(polygon, "--polygon");
    set = solveGrasps(arm, polygon, options, &pairs);
  } else {
    std::vector<ObjectCircle> c;
    for (size_t i = 0; i + 2 < o.circles.size(); i += 3) {
      c.push_back({{o.circles[i], o.circles[i + 1]}, o.circles[i + 2]});
    }
    set = c.size() == 1 ? solveGrasps(arm, c[0], options) : solveGrasps(arm, c[0], c[1], options);
  }
  // The object the grasps are judged against: the polygon, or the disc of the smallest
  // circle given (the object lies inside every object circle, and cir2 lies inside cir1).
  SceneObject object;
  if (!polygon.empty()) {
    object = SceneObject::makePolygon("polygon", polygon);
  } else {
    const ObjectCircle& c = set.circles.back();
    object = SceneObject::makeCircle("circle", c.center, c.radius);
  }
  object.friction = o.friction;
  std::vector<CaseOutput> cases;
  for (const auto& report : set.cases) {
    CaseOutput out{&report, {}, {}};
    for (const auto& f : report.families) {
      // Families of cases 1-4 are listed K at a time; cases 5-10 are finite circle
      // solutions, each listed once (its free wrap lengths at their middle).
      if (report.grasp_case <= 4) {
        for (const auto& g : f->enumerate(o.per_case)) out.configurations.push_back(g);
      } else {
        out.configurations.push_back(f->representative());
      }
    }
    for (const auto& g : out.configurations)
      out.ratings.push_back(evaluateGrasp(arm, g.q, object, o.squeeze));
    cases.push_back(std::move(out));
  }
  if (!o.svg.empty()) drawFigure(o.svg, arm, set, pairs, polygon, cases);

  nlohmann::json circles = nlohmann::json::array();
  for (const auto& c : set.circles) circles.push_back(circleJson(c));
  nlohmann::json case_list = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::json configurations = nlohmann::json::array();
    for (size_t k = 0; k < c.configurations.size(); ++k)
      configurations.push_back(configurationJson(c.configurations[k], c.ratings[k]));
    nlohmann::json j = {{"case", c.report->grasp_case},
                        {"feasible", c.report->feasible},
                        {"configurations", configurations}};
    if (!c.report->feasible) j["reason"] = c.report->reason;
    case_list.push_back(j);
  }
  nlohmann::json out = {{"arm", arm.name()},    {"wrap", o.wrap},     {"friction", o.friction},
                        {"squeeze", o.squeeze}, {"circles", circles}, {"cases", case_list}};
  if (!polygon.empty()) {
    nlohmann::json poly = nlohmann::json::array(), pair_list = nlohmann::json::array();
    for (const auto& p : polygon) poly.push_back(toJson(p));
    for (const auto& p : pairs) {
      pair_list.push_back({{"cir1", circleJson(p.cir1)},
                           {"cir2", circleJson(p.cir2)},
                           {"v1", toJson(p.v1)},
                           {"v2", toJson(p.v2)}});
    }
    out["polygon"] = poly;
    out["pairs"] = pair_list;
  }
  if (!o.svg.empty()) out["svg"] = o.svg;
  if (o.json) {
    printJson(out);
  } else {
    for (const auto& c : cases) {
      size_t closure = 0;
      double best = 0.0;
      for (const auto& q : c.ratings) {
        closure += q.force_closure ? 1 : 0;
        best = std::max(best, q.quality);
      }
      std::cout << "case " << c.report->grasp_case << ": "
                << (c.report->feasible
                        ? "feasible, " + std::to_string(c.configurations.size()) + " listed, " +
                              std::to_string(closure) + " force closure" +
                              (closure ? " (best quality " + std::to_string(best) + ")" : "")
                        : "infeasible: " + c.report->reason)
                << '\n';
    }
    if (!o.svg.empty()) std::cout << "Wrote " << o.svg << '\n';
  }
  return set.anyFeasible() ? kSolved : kNoSolution;
}

void addGraspsCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<GraspsOptions>();
  CLI::App* cmd =
      app.add_subcommand("grasps", "Grasping configurations of all cases for object circles");
  cmd->add_option("--arm", o->arm, "Built-in arm name or arm file")->capture_default_str();
  auto* circle = cmd->add_option("--circle", o->circles,
                                 "Object circle X Z R (m); twice for cir1 then cir2 (cases 7-10)")
                     ->expected(3)
                     ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--polygon", o->polygon,
                  "Object polygon x1 z1 x2 z2 ... (m): cases 1-6 on its enclosing circle, 7-10 "
                  "on its tangent pairs")
      ->excludes(circle);
  cmd->add_option("--wrap", o->wrap, "Wrap coefficient a in (0, 2]")->capture_default_str();
  cmd->add_option("--friction", o->friction,
                  "Coulomb friction of the object, for force closure and quality")
      ->capture_default_str();
  cmd->add_option("--squeeze", o->squeeze,
                  "How far (m) the tube may press into the object (checked, not solved for)")
      ->capture_default_str();
  cmd->add_option("--per-case", o->per_case, "Configurations listed per family (cases 1-4)")
      ->capture_default_str();
  cmd->add_option("--grid", o->grid,
                  "Cases 1-4: set-up starts from about G x G cells of (kappa1, s1)")
      ->check(rangeOf(1, kMaxGrid))
      ->capture_default_str();
  cmd->add_option("--svg", o->svg, "Draw one panel per case into this SVG file");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runGrasps(*o); });
}

const CommandRegistration registration(20, addGraspsCommand);
}  // namespace

}  // namespace cgrasp::cli
