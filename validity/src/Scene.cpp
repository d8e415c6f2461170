#include "cgrasp/validity/Scene.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/YamlReader.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

namespace {

/// True when closed segments [a, b] and [c, d] share a point.
bool segmentsTouch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                      const Eigen::Vector2d& r) {
    return r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
           r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) ||
         (d3 == 0 && onSegment(c, d, a)) || (d4 == 0 && onSegment(c, d, b));
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

class SceneParser : private detail::YamlReader {
 public:
  using YamlReader::guarded;
  SceneParser(std::string source, std::string base_dir)
      : YamlReader(std::move(source)), base_dir_(std::move(base_dir)) {}

  Scene parse(const std::string& text) {
    const YAML::Node root = load(text);
    if (!root.IsMap()) fail("", "expected a mapping with arm, start, target and objects");
    checkKeys(root, "", {"arm", "start", "wrap", "squeeze", "table_friction", "target", "objects"});
    Scene scene(loadSceneArm(root["arm"] ? scalar(root["arm"], "arm") : "octarm"));
    scene.source = source();
    if (!root["start"]) fail("start", "missing");
    scene.start = start(root["start"], scene.arm);
    if (root["wrap"]) scene.wrap = number(root["wrap"], "wrap");
    if (root["squeeze"]) scene.squeeze = number(root["squeeze"], "squeeze");
    if (root["table_friction"]) {
      scene.table_friction = number(root["table_friction"], "table_friction");
    }
    if (!root["target"]) fail("target", "missing");
    scene.target = scalar(root["target"], "target");
    const YAML::Node objects = root["objects"];
    if (!objects) fail("objects", "missing");
    if (!objects.IsSequence()) fail("objects", "expected a list of objects");
    for (size_t i = 0; i < objects.size(); ++i) {
      scene.objects.push_back(object(objects[i], "objects[" + std::to_string(i) + "]"));
    }
    validateScene(scene);
    return scene;
  }

 private:
  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "expected a list of numbers");
    std::vector<double> out;
    for (size_t i = 0; i < node.size(); ++i) {
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  Eigen::Vector2d point(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key);
    if (v.size() != 2) fail(key, "expected [x, z]");
    return {v[0], v[1]};
  }

  Arm loadSceneArm(const std::string& name) const {
    const std::vector<std::string> builtin = builtinArmNames();
    std::string path = name;
    if (std::find(builtin.begin(), builtin.end(), name) == builtin.end() &&
        std::filesystem::path(name).is_relative()) {
      path = (std::filesystem::path(base_dir_) / name).string();
    }
    try {
      return loadArm(path);
    } catch (const InputError& e) {
      fail("arm", e.what());
    }
  }

  Configuration start(const YAML::Node& node, const Arm& arm) const {
    if (!node.IsMap()) fail("start", "expected {kappa: [...], length: [...]}");
    checkKeys(node, "start", {"kappa", "length"});
    if (!node["kappa"]) fail("start.kappa", "missing");
    if (!node["length"]) fail("start.length", "missing");
    const std::vector<double> k = numbers(node["kappa"], "start.kappa");
    const std::vector<double> s = numbers(node["length"], "start.length");
    const auto n = static_cast<size_t>(arm.sectionCount());
    if (k.size() != n) {
      fail("start.kappa", "expected " + std::to_string(n) + " values (one per section), got " +
                              std::to_string(k.size()));
    }
    if (s.size() != n) {
      fail("start.length", "expected " + std::to_string(n) + " values (one per section), got " +
                               std::to_string(s.size()));
    }
    Configuration q(arm.sectionCount());
    for (size_t i = 0; i < n; ++i) {
      q.kappa[static_cast<int>(i)] = k[i];
      q.length[static_cast<int>(i)] = s[i];
    }
    return q;
  }

  SceneObject object(const YAML::Node& node, const std::string& where) const {
    SceneObject o = outline(node, where);
    if (node["height"]) o.height = number(node["height"], where + ".height");
    if (node["mass"]) o.mass = number(node["mass"], where + ".mass");
    if (node["friction"]) o.friction = number(node["friction"], where + ".friction");
    return o;
  }

  SceneObject outline(const YAML::Node& node, const std::string& where) const {
    if (!node.IsMap()) fail(where, "expected a mapping with id and a polygon, circle or box");
    checkKeys(node, where, {"id", "polygon", "circle", "box", "height", "mass", "friction"});
    if (!node["id"]) fail(where + ".id", "missing");
    const std::string id = scalar(node["id"], where + ".id");
    const int shapes = (node["polygon"] ? 1 : 0) + (node["circle"] ? 1 : 0) + (node["box"] ? 1 : 0);
    if (shapes != 1) {
      fail(where, "object '" + id + "' needs exactly one of polygon, circle, box (got " +
                      std::to_string(shapes) + ")");
    }
    if (const YAML::Node poly = node["polygon"]) {
      const std::string key = where + ".polygon";
      if (!poly.IsSequence()) fail(key, "expected a list of [x, z] vertices");
      std::vector<Eigen::Vector2d> vertices;
      for (size_t i = 0; i < poly.size(); ++i) {
        vertices.push_back(point(poly[i], key + "[" + std::to_string(i) + "]"));
      }
      return SceneObject::makePolygon(id, std::move(vertices));
    }
    if (const YAML::Node c = node["circle"]) {
      const std::string key = where + ".circle";
      if (!c.IsMap()) fail(key, "expected {center: [x, z], radius: r}");
      checkKeys(c, key, {"center", "radius"});
      if (!c["center"]) fail(key + ".center", "missing");
      if (!c["radius"]) fail(key + ".radius", "missing");
      return SceneObject::makeCircle(id, point(c["center"], key + ".center"),
                                     number(c["radius"], key + ".radius"));
    }
    const YAML::Node b = node["box"];
    const std::string key = where + ".box";
    if (!b.IsMap()) fail(key, "expected {center: [x, z], size: [w, d], yaw: a}");
    checkKeys(b, key, {"center", "size", "yaw"});
    if (!b["center"]) fail(key + ".center", "missing");
    if (!b["size"]) fail(key + ".size", "missing");
    const std::vector<double> size = numbers(b["size"], key + ".size");
    if (size.size() != 2) fail(key + ".size", "expected [width, depth]");
    return SceneObject::makeBox(id, point(b["center"], key + ".center"), {size[0], size[1]},
                                b["yaw"] ? number(b["yaw"], key + ".yaw") : 0.0);
  }

  std::string base_dir_;
};

}  // namespace

SceneObject SceneObject::makePolygon(std::string id, std::vector<Eigen::Vector2d> vertices) {
  SceneObject o;
  o.id = std::move(id);
  o.kind = Kind::Polygon;
  o.polygon = std::move(vertices);
  return o;
}

SceneObject SceneObject::makeCircle(std::string id, const Eigen::Vector2d& center, double radius) {
  SceneObject o;
  o.id = std::move(id);
  o.kind = Kind::Circle;
  o.center = center;
  o.radius = radius;
  return o;
}

SceneObject SceneObject::makeBox(std::string id, const Eigen::Vector2d& center,
                                 const Eigen::Vector2d& size, double yaw) {
  SceneObject o;
  o.id = std::move(id);
  o.kind = Kind::Box;
  o.center = center;
  o.size = size;
  o.yaw = yaw;
  return o;
}

std::vector<Eigen::Vector2d> SceneObject::outline() const {
  if (kind == Kind::Circle) return {};
  if (kind == Kind::Box) {
    const Eigen::Vector2d ux(std::cos(yaw), -std::sin(yaw)), uz(std::sin(yaw), std::cos(yaw));
    const Eigen::Vector2d hx = 0.5 * size.x() * ux, hz = 0.5 * size.y() * uz;
    std::vector<Eigen::Vector2d> c = {center - hx - hz, center + hx - hz, center + hx + hz,
                                      center - hx + hz};
    if (signedArea(c) < 0.0) std::reverse(c.begin(), c.end());
    return c;
  }
  std::vector<Eigen::Vector2d> p = polygon;
  if (signedArea(p) < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> SceneObject::bounds() const {
  if (kind == Kind::Circle) {
    return {center.array() - radius, center.array() + radius};
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& v : outline()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

int Scene::objectIndex(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

const SceneObject& Scene::targetObject() const {
  const int i = targetIndex();
  if (i < 0) throw InputError(source + ": target: no object has id '" + target + "'");
  return objects[static_cast<size_t>(i)];
}

namespace {
constexpr double kMinPolygonArea = 1e-10;
}  // namespace

void validateSqueeze(double squeeze, const Arm& arm, const std::string& name) {
  if (!std::isfinite(squeeze))
    throw InputError(name + ": expected a finite number, got " + num(squeeze));
  if (squeeze < 0.0) throw InputError(name + ": must not be negative, got " + num(squeeze));
  double min_radius = std::numeric_limits<double>::infinity();
  for (const auto& sec : arm.sections()) min_radius = std::min(min_radius, sec.radius);
  if (squeeze >= min_radius && squeeze > 0.0) {
    throw InputError(name + ": must be less than the smallest tube radius " + num(min_radius) +
                     " (the backbone itself would enter the target), got " + num(squeeze));
  }
}

void validatePolygon(const std::vector<Eigen::Vector2d>& p, const std::string& name) {
  auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError(key + ": " + problem);
  };
  const std::string& key = name;
  auto finite = [&](double v, const std::string& where) {
    if (!std::isfinite(v)) fail(where, "expected a finite number, got " + num(v));
  };
  if (p.size() < 3) {
    fail(key, "needs at least 3 vertices, got " + std::to_string(p.size()));
  }
  for (size_t k = 0; k < p.size(); ++k) {
    finite(p[k].x(), key + "[" + std::to_string(k) + "][0]");
    finite(p[k].y(), key + "[" + std::to_string(k) + "][1]");
  }
  const size_t n = p.size();
  for (size_t a = 0; a < n; ++a) {
    if ((p[a] - p[(a + 1) % n]).norm() == 0.0) {
      fail(key,
           "vertices " + std::to_string(a) + " and " + std::to_string((a + 1) % n) + " coincide");
    }
  }
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      const bool adjacent = b == a + 1 || (a == 0 && b == n - 1);
      if (adjacent) {
        // Adjacent edges share a vertex; they may not fold back onto each other.
        const size_t shared = (b == a + 1) ? b : a;
        const Eigen::Vector2d& s = p[shared];
        const Eigen::Vector2d& u = p[(shared + n - 1) % n];
        const Eigen::Vector2d& v = p[(shared + 1) % n];
        if (cross(u - s, v - s) == 0.0 && (u - s).dot(v - s) > 0.0) {
          fail(key, "edges at vertex " + std::to_string(shared) + " overlap");
        }
        continue;
      }
      if (segmentsTouch(p[a], p[(a + 1) % n], p[b], p[(b + 1) % n])) {
        fail(key,
             "self-intersecting: edge " + std::to_string(a) + " meets edge " + std::to_string(b));
      }
    }
  }
  const double area = std::abs(signedArea(p));
  double extent = 0.0;
  for (const auto& v : p) extent = std::max(extent, (v - p[0]).norm());
  if (!(area > 1e-12 * extent * extent)) fail(key, "zero area");
  // A sliver of 1e-25 m^2 is no object either, whatever its extent.
  if (!(area >= kMinPolygonArea)) {
    fail(key, "area " + num(area) + " m^2 is below " + num(kMinPolygonArea) +
                  " m^2 (a 10 um square): a degenerate outline");
  }
}

void validateScene(const Scene& scene) {
  auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError(scene.source + ": " + key + ": " + problem);
  };
  auto finite = [&](double v, const std::string& key) {
    if (!std::isfinite(v)) fail(key, "expected a finite number, got " + num(v));
  };
  const Arm& arm = scene.arm;
  finite(scene.wrap, "wrap");
  if (!(scene.wrap > 0.0 && scene.wrap <= 2.0))
    fail("wrap", "must be in (0, 2], got " + num(scene.wrap));
  finite(scene.table_friction, "table_friction");
  if (!(scene.table_friction >= 0.0 && scene.table_friction <= 10.0)) {
    fail("table_friction", "must be in [0, 10], got " + num(scene.table_friction));
  }
  validateSqueeze(scene.squeeze, arm, scene.source + ": squeeze");
  const Configuration& q = scene.start;
  if (q.sections() != arm.sectionCount()) {
    fail("start", "expected " + std::to_string(arm.sectionCount()) + " sections, got " +
                      std::to_string(q.sections()));
  }
  for (int i = 0; i < q.sections(); ++i) {
    const std::string k = "start.kappa[" + std::to_string(i) + "]";
    const std::string s = "start.length[" + std::to_string(i) + "]";
    finite(q.kappa[i], k);
    finite(q.length[i], s);
    const SectionSpec& sec = arm.section(i);
    if (!sec.kappa.contains(q.kappa[i], 1e-12)) {
      fail(k, num(q.kappa[i]) + " is outside section " + std::to_string(i + 1) + "'s range [" +
                  num(sec.kappa.min) + ", " + num(sec.kappa.max) + "]");
    }
    if (!sec.length.contains(q.length[i], 1e-12)) {
      fail(s, num(q.length[i]) + " is outside section " + std::to_string(i + 1) + "'s range [" +
                  num(sec.length.min) + ", " + num(sec.length.max) + "]");
    }
    if (!sec.admits(q.kappa[i], q.length[i])) {
      fail("start", "section " + std::to_string(i + 1) + " (kappa " + num(q.kappa[i]) +
                        ", length " + num(q.length[i]) + ") is outside its coupled limits");
    }
    if (std::abs(q.phi[i]) > 0.0) fail("start", "a planar scene needs phi = 0");
  }
  std::set<std::string> ids;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    if (o.id.empty()) fail(where + ".id", "must not be empty");
    if (!ids.insert(o.id).second) fail(where + ".id", "duplicate id '" + o.id + "'");
    finite(o.height, where + ".height");
    finite(o.mass, where + ".mass");
    finite(o.friction, where + ".friction");
    // Bounded to what the physics can model (CONVENTIONS.md §10): a 1e-12 kg or 1e-9 m object,
    // or a friction of 1e300, stalls or blows up MuJoCo instead of describing an object.
    if (!(o.height >= 1e-3 && o.height <= 10.0))
      fail(where + ".height", "must be in [0.001, 10] m, got " + num(o.height));
    if (!(o.mass >= 1e-3 && o.mass <= 1e3))
      fail(where + ".mass", "must be in [0.001, 1000] kg, got " + num(o.mass));
    if (!(o.friction >= 0.0 && o.friction <= 10.0))
      fail(where + ".friction", "must be in [0, 10], got " + num(o.friction));
    switch (o.kind) {
      case SceneObject::Kind::Circle:
        finite(o.center.x(), where + ".circle.center[0]");
        finite(o.center.y(), where + ".circle.center[1]");
        finite(o.radius, where + ".circle.radius");
        if (!(o.radius > 0.0))
          fail(where + ".circle.radius", "must be positive, got " + num(o.radius));
        break;
      case SceneObject::Kind::Box:
        finite(o.center.x(), where + ".box.center[0]");
        finite(o.center.y(), where + ".box.center[1]");
        finite(o.size.x(), where + ".box.size[0]");
        finite(o.size.y(), where + ".box.size[1]");
        finite(o.yaw, where + ".box.yaw");
        if (!(o.size.x() > 0.0) || !(o.size.y() > 0.0)) {
          fail(where + ".box.size", "width and depth must be positive, got [" + num(o.size.x()) +
                                        ", " + num(o.size.y()) + "]");
        }
        break;
      case SceneObject::Kind::Polygon:
        validatePolygon(o.polygon, scene.source + ": " + where + ".polygon");
        break;
    }
  }
  if (scene.target.empty()) fail("target", "missing");
  if (scene.objectIndex(scene.target) < 0) {
    fail("target", "no object has id '" + scene.target + "'");
  }
}

Scene loadScene(const std::string& path) {
  const std::string text = readInputFile(path, "scene file");
  const std::filesystem::path p(path);
  return parseScene(text, path, p.has_parent_path() ? p.parent_path().string() : ".");
}

Scene parseScene(const std::string& yaml_text, const std::string& source,
                 const std::string& base_dir) {
  SceneParser parser(source, base_dir);
  return parser.guarded([&] { return parser.parse(yaml_text); });
}

}  // namespace cgrasp
