#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

namespace {
// yaml-cpp's emitter does the quoting and escaping; ids and the arm reference are always
// double-quoted so that ids such as "yes" or "1" stay strings.
void pair(YAML::Emitter& out, const Eigen::Vector2d& p) {
  out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
}

void list(YAML::Emitter& out, const SectionVector& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < v.size(); ++i) out << v[i];
  out << YAML::EndSeq;
}

void object(YAML::Emitter& out, const SceneObject& o) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted
      << o.id;
  switch (o.kind) {
    case SceneObject::Kind::Polygon:
      out << YAML::Key << "polygon" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& p : o.polygon) pair(out, p);
      out << YAML::EndSeq;
      break;
    case SceneObject::Kind::Circle:
      out << YAML::Key << "circle" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "center" << YAML::Value;
      pair(out, o.center);
      out << YAML::Key << "radius" << YAML::Value << o.radius << YAML::EndMap;
      break;
    case SceneObject::Kind::Box:
      out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "center" << YAML::Value;
      pair(out, o.center);
      out << YAML::Key << "size" << YAML::Value;
      pair(out, o.size);
      out << YAML::Key << "yaw" << YAML::Value << o.yaw << YAML::EndMap;
      break;
  }
  // Physical keys only where they differ from §10's defaults, so that planning scenes stay
  // as short as the conventions show them.
  if (o.height != kDefaultObjectHeight) out << YAML::Key << "height" << YAML::Value << o.height;
  if (o.mass != kDefaultObjectMass) out << YAML::Key << "mass" << YAML::Value << o.mass;
  if (o.friction != kDefaultObjectFriction) {
    out << YAML::Key << "friction" << YAML::Value << o.friction;
  }
  out << YAML::EndMap;
}
}  // namespace

std::string sceneToYaml(const Scene& scene, const std::string& arm_ref,
                        const std::string& comment) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "arm" << YAML::Value << YAML::DoubleQuoted << arm_ref;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "kappa" << YAML::Value;
  list(out, scene.start.kappa);
  out << YAML::Key << "length" << YAML::Value;
  list(out, scene.start.length);
  out << YAML::EndMap;
  out << YAML::Key << "wrap" << YAML::Value << scene.wrap;
  out << YAML::Key << "squeeze" << YAML::Value << scene.squeeze;
  if (scene.table_friction != kDefaultTableFriction) {
    out << YAML::Key << "table_friction" << YAML::Value << scene.table_friction;
  }
  out << YAML::Key << "target" << YAML::Value << YAML::DoubleQuoted << scene.target;
  out << YAML::Key << "objects" << YAML::Value;
  if (scene.objects.empty()) {
    out << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
  } else {
    out << YAML::BeginSeq;
    for (const SceneObject& o : scene.objects) object(out, o);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  if (!out.good()) throw InputError("scene writer: " + out.GetLastError());
  const std::string header = comment.empty() ? "" : "# " + oneLine(comment) + "\n";
  return header + out.c_str() + "\n";
}

void writeSceneFile(const std::string& path, const Scene& scene, const std::string& arm_ref,
                    const std::string& comment) {
  std::ofstream file(path);
  if (!file) throw InputError(path + ": cannot write the scene file");
  file << sceneToYaml(scene, arm_ref, comment);
  if (!file) throw InputError(path + ": write failed");
}

}  // namespace cgrasp
