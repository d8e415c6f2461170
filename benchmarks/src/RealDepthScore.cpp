#include "cgrasp/benchmarks/RealDepthScore.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "cgrasp/common/InputError.h"

namespace cgrasp::bench {

namespace fs = std::filesystem;

std::vector<RealFrame> listRealFrames(const std::string& folder) {
  std::vector<RealFrame> frames;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return frames;
  const std::string suffix = "_truth.json";
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() <= suffix.size() ||
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string name = file.substr(0, file.size() - suffix.size());
    const fs::path base = fs::path(folder) / name;
    RealFrame f{name, base.string() + "_depth.png", base.string() + "_camera.yaml",
                entry.path().string()};
    if (fs::exists(f.depth) && fs::exists(f.camera)) frames.push_back(f);
  }
  std::sort(frames.begin(), frames.end(),
            [](const RealFrame& a, const RealFrame& b) { return a.name < b.name; });
  return frames;
}

std::string realDepthFolder(const std::string& argument, const std::string& source_dir) {
  if (!argument.empty()) return argument;
  if (const char* env = std::getenv("CGRASP_REAL_DEPTH"); env && *env) return env;
  return (fs::path(source_dir) / ".." / "shared" / "data" / "real-depth")
      .lexically_normal()
      .string();
}

FrameTruth loadFrameTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open truth file");
  FrameTruth truth;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    truth.scene = j.value("scene", fs::path(path).stem().string());
    for (const auto& u : j.at("units")) {
      TruthUnit unit;
      unit.id = u.at("id").get<std::string>();
      for (const auto& v : u.at("polygon")) {
        unit.polygon.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
      }
      const auto& c = u.at("circle");
      unit.circle.center =
          Eigen::Vector2d(c.at("center").at(0).get<double>(), c.at("center").at(1).get<double>());
      unit.circle.radius = c.at("radius").get<double>();
      unit.height = u.value("height", 0.0);
      truth.units.push_back(std::move(unit));
    }
    for (const auto& group : j.value("near", nlohmann::json::array())) {
      std::vector<std::string> ids;
      for (const auto& id : group) ids.push_back(id.get<std::string>());
      truth.near.push_back(std::move(ids));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  return truth;
}

int FrameScore::within(double tolerance) const {
  return static_cast<int>(std::count_if(units.begin(), units.end(), [&](const UnitScore& u) {
    return u.found && u.center_error <= tolerance && u.radius_error <= tolerance;
  }));
}

namespace {

bool areNear(const FrameTruth& truth, const std::string& a, const std::string& b) {
  for (const auto& group : truth.near) {
    if (std::count(group.begin(), group.end(), a) && std::count(group.begin(), group.end(), b)) {
      return true;
    }
  }
  return false;
}

}  // namespace

FrameScore scoreFrame(const FrameTruth& truth, const perception::DetectionResult& result) {
  FrameScore score;
  score.detections = static_cast<int>(result.objects.size());
  std::vector<ObjectCircle> circles;
  for (const auto& d : result.objects) circles.push_back(minimumEnclosingCircle(d.outline));
  struct Pair {
    double distance;
    size_t unit, detection;
  };
  std::vector<Pair> pairs;
  for (size_t u = 0; u < truth.units.size(); ++u) {
    for (size_t d = 0; d < circles.size(); ++d) {
      const double dist = (circles[d].center - truth.units[u].circle.center).norm();
      if (dist < truth.units[u].circle.radius) pairs.push_back({dist, u, d});
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<int> unit_to(truth.units.size(), -1), detection_to(circles.size(), -1);
  for (const Pair& p : pairs) {
    if (unit_to[p.unit] >= 0 || detection_to[p.detection] >= 0) continue;
    unit_to[p.unit] = static_cast<int>(p.detection);
    detection_to[p.detection] = static_cast<int>(p.unit);
  }
  score.units.resize(truth.units.size());
  for (size_t u = 0; u < truth.units.size(); ++u) {
    UnitScore& s = score.units[u];
    s.unit = truth.units[u].id;
    ObjectCircle reference = truth.units[u].circle;
    int d = unit_to[u];
    if (d < 0) {
      // Reported merged with a near unit: the detection that unit matched covers this one.
      for (size_t v = 0; v < truth.units.size() && d < 0; ++v) {
        if (v == u || unit_to[v] < 0 || !areNear(truth, s.unit, truth.units[v].id)) continue;
        const ObjectCircle& c = circles[static_cast<size_t>(unit_to[v])];
        if ((c.center - truth.units[u].circle.center).norm() < c.radius) d = unit_to[v];
      }
    }
    if (d < 0) continue;
    // A detection claimed by two near units is scored against their joined outlines.
    for (size_t v = 0; v < truth.units.size(); ++v) {
      if (v == u || !areNear(truth, s.unit, truth.units[v].id)) continue;
      const ObjectCircle& c = circles[static_cast<size_t>(d)];
      if ((c.center - truth.units[v].circle.center).norm() < c.radius &&
          (unit_to[v] < 0 || unit_to[v] == d)) {
        std::vector<Eigen::Vector2d> joined = truth.units[u].polygon;
        joined.insert(joined.end(), truth.units[v].polygon.begin(), truth.units[v].polygon.end());
        reference = minimumEnclosingCircle(joined);
        s.merged = true;
      }
    }
    s.found = true;
    s.detection = result.objects[static_cast<size_t>(d)].id;
    s.truncated = result.objects[static_cast<size_t>(d)].truncated;
    s.center_error = (circles[static_cast<size_t>(d)].center - reference.center).norm();
    s.radius_error = std::abs(circles[static_cast<size_t>(d)].radius - reference.radius);
  }
  for (size_t d = 0; d < circles.size(); ++d) {
    bool used = detection_to[d] >= 0;
    for (const UnitScore& s : score.units) used = used || s.detection == result.objects[d].id;
    score.phantoms += used ? 0 : 1;
  }
  return score;
}

}  // namespace cgrasp::bench
