#include "cgrasp/perception/Camera.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/YamlReader.h"
#include "cgrasp/perception/CameraInfo.h"

namespace cgrasp::perception {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

class CameraParser : private detail::YamlReader {
 public:
  using YamlReader::guarded;
  CameraParser(std::string source, std::string folder)
      : YamlReader(std::move(source)), folder_(std::move(folder)) {}

  CameraModel parse(const std::string& text) {
    const YAML::Node root = load(text);
    if (!root.IsMap()) fail("", "expected a mapping with width, height, intrinsics, extrinsics");
    checkKeys(root, "",
              {"width", "height", "intrinsics", "intrinsics_file", "extrinsics", "depth_scale",
               "depth_range"});
    CameraModel c;
    c.source = source();
    if (root["intrinsics"] && root["intrinsics_file"]) {
      fail("intrinsics_file", "give either intrinsics or intrinsics_file, not both");
    }
    if (const YAML::Node file = root["intrinsics_file"]) {
      intrinsicsFromCameraInfo(root, scalar(file, "intrinsics_file"), &c);
    } else {
      c.width = integer(required(root, "width", ""), "width");
      c.height = integer(required(root, "height", ""), "height");
      const YAML::Node in = required(root, "intrinsics", "");
      if (!in.IsMap()) fail("intrinsics", "expected {fx, fy, cx, cy}");
      checkKeys(in, "intrinsics", {"fx", "fy", "cx", "cy"});
      c.intrinsics.fx = number(required(in, "fx", "intrinsics"), "intrinsics.fx");
      c.intrinsics.fy = number(required(in, "fy", "intrinsics"), "intrinsics.fy");
      c.intrinsics.cx = number(required(in, "cx", "intrinsics"), "intrinsics.cx");
      c.intrinsics.cy = number(required(in, "cy", "intrinsics"), "intrinsics.cy");
    }
    const YAML::Node ex = required(root, "extrinsics", "");
    if (!ex.IsMap()) fail("extrinsics", "expected {translation, rotation or look_at}");
    checkKeys(ex, "extrinsics", {"translation", "rotation", "look_at"});
    c.translation = vector3(required(ex, "translation", "extrinsics"), "extrinsics.translation");
    if (ex["rotation"] && ex["look_at"]) {
      fail("extrinsics", "give either rotation or look_at, not both");
    }
    if (ex["rotation"]) {
      c.rotation = matrix3(ex["rotation"], "extrinsics.rotation");
    } else if (const YAML::Node look = ex["look_at"]) {
      if (!look.IsMap()) fail("extrinsics.look_at", "expected {target: [x, y, z], up: [x, y, z]}");
      checkKeys(look, "extrinsics.look_at", {"target", "up"});
      const Eigen::Vector3d target =
          vector3(required(look, "target", "extrinsics.look_at"), "extrinsics.look_at.target");
      const Eigen::Vector3d up =
          vector3(required(look, "up", "extrinsics.look_at"), "extrinsics.look_at.up");
      try {
        c.rotation = lookAtRotation(c.translation, target, up);
      } catch (const InputError& e) {
        fail("extrinsics.look_at", e.what());
      }
    } else {
      fail("extrinsics", "missing rotation (or look_at)");
    }
    if (root["depth_scale"]) c.depth_scale = number(root["depth_scale"], "depth_scale");
    if (const YAML::Node range = root["depth_range"]) {
      if (!range.IsSequence() || range.size() != 2) fail("depth_range", "expected [min, max]");
      c.min_depth = number(range[0], "depth_range[0]");
      c.max_depth = number(range[1], "depth_range[1]");
    }
    validateCamera(c);
    return c;
  }

 private:
  /// Size, intrinsics and distortion from a camera_info file; its own errors name it, and a
  /// width or height given here as well must agree with it.
  void intrinsicsFromCameraInfo(const YAML::Node& root, const std::string& file,
                                CameraModel* c) const {
    const std::filesystem::path path(file);
    const std::string resolved = path.is_absolute() ? file : (folder_ / path).string();
    if (!std::filesystem::is_regular_file(resolved)) {
      fail("intrinsics_file", "cannot open camera_info file " + resolved);
    }
    const CameraInfo info = loadCameraInfo(resolved);
    c->width = info.width;
    c->height = info.height;
    c->intrinsics = info.intrinsics;
    c->distortion = info.distortion;
    for (const char* key : {"width", "height"}) {
      if (!root[key]) continue;
      const int given = integer(root[key], key);
      const int expected = std::string(key) == "width" ? info.width : info.height;
      if (given != expected) {
        fail(key, std::to_string(given) + " disagrees with " + resolved + " (" +
                      std::to_string(expected) + ")");
      }
    }
  }

  int integer(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (v != std::floor(v) || v < 1 || v > 32768) {
      fail(key, "expected a whole number of pixels in 1..32768, got " + node.as<std::string>());
    }
    return static_cast<int>(v);
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) fail(key, "expected [x, y, z]");
    return {number(node[0], key + "[0]"), number(node[1], key + "[1]"),
            number(node[2], key + "[2]")};
  }

  Eigen::Matrix3d matrix3(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) fail(key, "expected 3 rows of 3 numbers");
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
      const std::string row = key + "[" + std::to_string(r) + "]";
      const YAML::Node n = node[static_cast<size_t>(r)];
      if (!n.IsSequence() || n.size() != 3) fail(row, "expected 3 numbers");
      for (int k = 0; k < 3; ++k) {
        m(r, k) = number(n[static_cast<size_t>(k)], row + "[" + std::to_string(k) + "]");
      }
    }
    return m;
  }

  std::filesystem::path folder_;
};

}  // namespace

bool CameraModel::project(const Eigen::Vector3d& p_base, double* u, double* v,
                          double* depth) const {
  const Eigen::Vector3d p = rotation.transpose() * (p_base - translation);
  if (!(p.z() > 0.0)) return false;
  const Eigen::Vector2d q = distortion.distort(Eigen::Vector2d(p.x() / p.z(), p.y() / p.z()));
  *u = intrinsics.fx * q.x() + intrinsics.cx;
  *v = intrinsics.fy * q.y() + intrinsics.cy;
  *depth = p.z();
  return true;
}

Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                               const Eigen::Vector3d& up) {
  const Eigen::Vector3d view = target - eye;
  if (!(view.norm() > 1e-9)) throw InputError("target coincides with the camera position");
  const Eigen::Vector3d z = view.normalized();
  // The image's y axis points down, so it is the component of -up orthogonal to the view.
  const Eigen::Vector3d down = -up;
  const Eigen::Vector3d y_raw = down - down.dot(z) * z;
  if (!(y_raw.norm() > 1e-6 * std::max(1.0, up.norm()))) {
    throw InputError("up is parallel to the viewing direction");
  }
  const Eigen::Vector3d y = y_raw.normalized();
  Eigen::Matrix3d r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

void validateCamera(const CameraModel& c) {
  auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError(c.source + ": " + key + ": " + problem);
  };
  if (c.width < 1 || c.height < 1) {
    fail("width", "image size must be positive, got " + std::to_string(c.width) + "x" +
                      std::to_string(c.height));
  }
  const PinholeIntrinsics& k = c.intrinsics;
  if (!(k.fx > 0.0) || !std::isfinite(k.fx))
    fail("intrinsics.fx", "must be positive, got " + num(k.fx));
  if (!(k.fy > 0.0) || !std::isfinite(k.fy))
    fail("intrinsics.fy", "must be positive, got " + num(k.fy));
  if (!std::isfinite(k.cx)) fail("intrinsics.cx", "must be finite");
  if (!std::isfinite(k.cy)) fail("intrinsics.cy", "must be finite");
  // A focal length far off the image size (a unit slip: metres for pixels) would only show
  // later as a table that cannot be found; a pinhole camera sees 1 to 175 degrees.
  for (const auto& [key, f, pixels] : {std::make_tuple("intrinsics.fx", k.fx, c.width),
                                       std::make_tuple("intrinsics.fy", k.fy, c.height)}) {
    const double fov = 2.0 * std::atan(0.5 * pixels / f) * 180.0 / M_PI;
    if (!(fov >= 1.0 && fov <= 175.0)) {
      fail(key, num(f) + " px over " + std::to_string(pixels) + " px is a field of view of " +
                    num(fov) + " degrees; expected 1 to 175 (a focal length in pixels)");
    }
  }
  const PlumbBob& d = c.distortion;
  for (double v : {d.k1, d.k2, d.p1, d.p2, d.k3}) {
    if (!std::isfinite(v)) fail("distortion", "coefficients must be finite");
  }
  if (!c.translation.allFinite()) fail("extrinsics.translation", "must be finite");
  const double orth =
      (c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!c.rotation.allFinite() || !(orth < 1e-6)) {
    fail("extrinsics.rotation", "not orthonormal (|R^T R - I| = " + num(orth) + ")");
  }
  if (!(c.rotation.determinant() > 0.0)) {
    fail("extrinsics.rotation", "a reflection (determinant -1), not a rotation");
  }
  if (!(c.depth_scale > 0.0) || !std::isfinite(c.depth_scale)) {
    fail("depth_scale", "must be a positive number of metres per unit, got " + num(c.depth_scale));
  }
  if (!(c.min_depth >= 0.0) || !(c.max_depth > c.min_depth)) {
    fail("depth_range",
         "expected 0 <= min < max, got [" + num(c.min_depth) + ", " + num(c.max_depth) + "]");
  }
}

CameraModel loadCamera(const std::string& path) {
  return parseCamera(readInputFile(path, "camera file"), path,
                     std::filesystem::path(path).parent_path().string());
}

CameraModel parseCamera(const std::string& yaml_text, const std::string& source,
                        const std::string& folder) {
  CameraParser parser(source, folder.empty() ? "." : folder);
  return parser.guarded([&] { return parser.parse(yaml_text); });
}

}  // namespace cgrasp::perception
