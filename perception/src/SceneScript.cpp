#include "cgrasp/perception/SceneScript.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/YamlReader.h"

namespace cgrasp::perception {

SceneObject translated(const SceneObject& object, const Eigen::Vector2d& offset) {
  SceneObject moved = object;
  moved.center += offset;
  for (Eigen::Vector2d& v : moved.polygon) v += offset;
  return moved;
}

Scene SceneScript::at(double t) const {
  Scene s = scene;
  for (const ObjectMove& m : moves) {
    const double share = std::clamp((t - m.start) / (m.end - m.start), 0.0, 1.0);
    const int i = s.objectIndex(m.object);
    s.objects[static_cast<size_t>(i)] = translated(s.objects[static_cast<size_t>(i)], share * m.by);
  }
  return s;
}

int SceneScript::frameCount() const {
  return static_cast<int>(std::floor(duration / period + 1e-9)) + 1;
}

SceneScript loadSceneScript(const std::string& path) {
  const std::string text = readInputFile(path, "scene script");
  const detail::YamlReader r(path);
  const std::filesystem::path base = std::filesystem::path(path).has_parent_path()
                                         ? std::filesystem::path(path).parent_path()
                                         : std::filesystem::path(".");
  return r.guarded([&] {
    const YAML::Node root = r.load(text);
    if (!root.IsMap()) r.fail("", "expected a map with scene, period, duration and moves");
    r.checkKeys(root, "", {"scene", "period", "duration", "moves"});
    const std::string scene_path = r.scalar(r.required(root, "scene", ""), "scene");
    SceneScript script(loadScene((base / scene_path).string()));
    script.source = path;
    script.period = r.number(r.required(root, "period", ""), "period");
    if (!(script.period > 0.0)) r.fail("period", "must be positive (s)");
    script.duration = r.number(r.required(root, "duration", ""), "duration");
    if (!(script.duration >= 0.0)) r.fail("duration", "must not be negative (s)");
    if (script.duration / script.period > 100000.0) r.fail("duration", "over 100000 frames");
    if (root["moves"]) {
      const YAML::Node moves = root["moves"];
      if (!moves.IsSequence()) r.fail("moves", "expected a list");
      for (size_t i = 0; i < moves.size(); ++i) {
        const std::string where = "moves[" + std::to_string(i) + "]";
        const YAML::Node m = moves[i];
        if (!m.IsMap()) r.fail(where, "expected {object, start, end, by}");
        r.checkKeys(m, where, {"object", "start", "end", "by"});
        ObjectMove move;
        move.object = r.scalar(r.required(m, "object", where), where + ".object");
        if (script.scene.objectIndex(move.object) < 0)
          r.fail(where + ".object", "the scene has no object '" + move.object + "'");
        move.start = r.number(r.required(m, "start", where), where + ".start");
        move.end = r.number(r.required(m, "end", where), where + ".end");
        if (!(move.end > move.start)) r.fail(where + ".end", "must be after start");
        const YAML::Node by = r.required(m, "by", where);
        if (!by.IsSequence() || by.size() != 2) r.fail(where + ".by", "expected [dx, dz] in m");
        move.by = {r.number(by[0], where + ".by"), r.number(by[1], where + ".by")};
        script.moves.push_back(move);
      }
    }
    return script;
  });
}

}  // namespace cgrasp::perception
