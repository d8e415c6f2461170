#include "cgrasp/perception/CameraInfo.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/YamlReader.h"

namespace cgrasp::perception {

namespace {

class CameraInfoParser : private detail::YamlReader {
 public:
  using YamlReader::guarded;
  explicit CameraInfoParser(std::string source) : YamlReader(std::move(source)) {}

  CameraInfo parse(const std::string& text) {
    const YAML::Node root = load(text);
    if (!root.IsMap()) fail("", "expected a camera_info mapping (image_width, camera_matrix, ...)");
    checkKeys(root, "",
              {"image_width", "image_height", "camera_name", "camera_matrix", "distortion_model",
               "distortion_coefficients", "rectification_matrix", "projection_matrix"});
    CameraInfo info;
    if (root["camera_name"]) info.name = scalar(root["camera_name"], "camera_name");
    info.width = pixels(required(root, "image_width", ""), "image_width");
    info.height = pixels(required(root, "image_height", ""), "image_height");
    const std::vector<double> k =
        matrix(required(root, "camera_matrix", ""), "camera_matrix", 3, 3);
    if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
      fail("camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
    }
    info.intrinsics = {k[0], k[4], k[2], k[5]};
    if (!(k[0] > 0.0) || !(k[4] > 0.0)) fail("camera_matrix", "focal lengths must be positive");
    const std::string model =
        root["distortion_model"] ? scalar(root["distortion_model"], "distortion_model") : "";
    std::vector<double> c;
    if (const YAML::Node d = root["distortion_coefficients"]) {
      // Its length is the model's to judge (below): take the declared cols, so that data
      // of another length is reported against them ("expected 5 numbers").
      const YAML::Node cols = d.IsMap() ? d["cols"] : YAML::Node();
      const double n = cols ? number(cols, "distortion_coefficients.cols") : 0.0;
      if (!(n >= 0.0 && n <= 16.0 && n == std::floor(n))) {
        fail("distortion_coefficients.cols", "expected a whole number in 0..16");
      }
      c = matrix(d, "distortion_coefficients", 1, static_cast<int>(n));
    }
    if (model == "plumb_bob") {
      if (c.size() != 5) {
        fail("distortion_coefficients",
             "plumb_bob needs 5 coefficients (k1 k2 p1 p2 k3), got " + std::to_string(c.size()));
      }
      info.distortion = {c[0], c[1], c[2], c[3], c[4]};
    } else if (model.empty() || model == "none") {
      for (double v : c) {
        if (v != 0.0) fail("distortion_model", "coefficients given but the model is not plumb_bob");
      }
    } else {
      fail("distortion_model", "'" + model + "' is not supported (plumb_bob is)");
    }
    if (const YAML::Node r = root["rectification_matrix"]) {
      const std::vector<double> m = matrix(r, "rectification_matrix", 3, 3);
      for (int i = 0; i < 9; ++i) {
        if (std::abs(m[static_cast<size_t>(i)] - (i % 4 == 0 ? 1.0 : 0.0)) > 1e-9) {
          fail("rectification_matrix",
               "must be the identity (a stereo rectification is not a "
               "depth camera's)");
        }
      }
    }
    if (const YAML::Node p = root["projection_matrix"]) matrix(p, "projection_matrix", 3, 4);
    return info;
  }

 private:
  int pixels(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (v != std::floor(v) || v < 1 || v > 32768) {
      fail(key, "expected a whole number of pixels in 1..32768, got " + node.as<std::string>());
    }
    return static_cast<int>(v);
  }

  /// {rows, cols, data} with rows x cols finite numbers, row-major.
  std::vector<double> matrix(const YAML::Node& node, const std::string& key, int rows,
                             int cols) const {
    if (!node.IsMap()) fail(key, "expected {rows, cols, data}");
    checkKeys(node, key, {"rows", "cols", "data"});
    const double r = number(required(node, "rows", key), key + ".rows");
    const double c = number(required(node, "cols", key), key + ".cols");
    if (r != rows || c != cols) {
      fail(key, "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " +
                    node["rows"].as<std::string>() + "x" + node["cols"].as<std::string>());
    }
    const YAML::Node data = required(node, "data", key);
    const auto n = static_cast<size_t>(rows * cols);
    if (!data.IsSequence() || data.size() != n) {
      fail(key + ".data", "expected " + std::to_string(n) + " numbers");
    }
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) {
      out[i] = number(data[i], key + ".data[" + std::to_string(i) + "]");
    }
    return out;
  }
};

}  // namespace

CameraInfo loadCameraInfo(const std::string& path) {
  return parseCameraInfo(readInputFile(path, "camera_info file"), path);
}

CameraInfo parseCameraInfo(const std::string& yaml_text, const std::string& source) {
  CameraInfoParser parser(source);
  return parser.guarded([&] { return parser.parse(yaml_text); });
}

}  // namespace cgrasp::perception
