#include "cgrasp/perception/SceneWriter.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "cgrasp/kinematics/InputError.h"

namespace cgrasp::perception {

namespace {

/// Fixed micrometre rounding, printed without trailing zeros.
std::string metres(double v) {
  double r = std::round(v * 1e6) / 1e6;
  if (r == 0.0) r = 0.0;  // no "-0"
  std::ostringstream os;
  os.precision(15);
  os << r;
  return os.str();
}

std::string pair(const Eigen::Vector2d& p) {
  return "[" + metres(p.x()) + ", " + metres(p.y()) + "]";
}

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + metres(v[i]);
  return s + "]";
}

/// Ids are written quoted so that ids such as "yes" or "1" stay strings.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string sceneToYaml(const Scene& scene, const std::string& arm_ref,
                        const std::string& comment) {
  std::ostringstream y;
  if (!comment.empty()) y << "# " << comment << "\n";
  y << "arm: " << quoted(arm_ref) << "\n";
  y << "start: {kappa: " << list(scene.start.kappa) << ", length: " << list(scene.start.length)
    << "}\n";
  y << "wrap: " << metres(scene.wrap) << "\n";
  y << "squeeze: " << metres(scene.squeeze) << "\n";
  y << "target: " << quoted(scene.target) << "\n";
  if (scene.objects.empty()) {
    y << "objects: []\n";
    return y.str();
  }
  y << "objects:\n";
  for (const SceneObject& o : scene.objects) {
    y << "  - {id: " << quoted(o.id) << ", ";
    switch (o.kind) {
      case SceneObject::Kind::Polygon: {
        y << "polygon: [";
        for (size_t i = 0; i < o.polygon.size(); ++i) y << (i ? ", " : "") << pair(o.polygon[i]);
        y << "]}\n";
        break;
      }
      case SceneObject::Kind::Circle:
        y << "circle: {center: " << pair(o.center) << ", radius: " << metres(o.radius) << "}}\n";
        break;
      case SceneObject::Kind::Box:
        y << "box: {center: " << pair(o.center) << ", size: " << pair(o.size)
          << ", yaw: " << metres(o.yaw) << "}}\n";
        break;
    }
  }
  return y.str();
}

void writeSceneFile(const std::string& path, const Scene& scene, const std::string& arm_ref,
                    const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the scene file");
  out << sceneToYaml(scene, arm_ref, comment);
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace cgrasp::perception
