#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/CameraInfo.h"
#include "support/TempFiles.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

const std::string kInfo = R"(image_width: 640
image_height: 480
camera_name: depth_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [570.3, 0, 319.5, 0, 571.2, 240.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.28, 0.07, 0.001, -0.0005, 0.01]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [570.3, 0, 319.5, 0, 0, 571.2, 240.5, 0, 0, 0, 1, 0]
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string infoError(const std::string& text) {
  try {
    parseCameraInfo(text, "info.yaml");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find('\n') == std::string::npos);
    return m;
  }
  return "";
}

std::string folder() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("cgrasp_caminfo_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  cgrasp::test::removeAtExit(dir.string());
  return dir.string();
}

const std::string kPose = R"(extrinsics:
  translation: [0.0, 1.2, 0.7]
  rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
)";

}  // namespace

TEST_CASE("plumb_bob distortion of a point computed by hand, and its inverse") {
  const PlumbBob lens{-0.28, 0.07, 0.001, -0.0005, 0.01};
  // (x, y) = (0.3, -0.2): r^2 = 0.13, radial = 1 - 0.28 r^2 + 0.07 r^4 + 0.01 r^6
  // = 0.96480497; x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2) = 0.289166491,
  // y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y = -0.192690994.
  const Eigen::Vector2d q = lens.distort({0.3, -0.2});
  CHECK(q.x() == Approx(0.289166491).margin(1e-9));
  CHECK(q.y() == Approx(-0.192690994).margin(1e-9));
  const Eigen::Vector2d p = lens.undistort({0.289166491, -0.192690994});
  CHECK(p.x() == Approx(0.3).margin(1e-8));
  CHECK(p.y() == Approx(-0.2).margin(1e-8));
  // Across the field of view of a 640x480 Kinect (|x| < 0.62, |y| < 0.47).
  for (double x : {-0.6, -0.25, 0.0, 0.4, 0.6}) {
    for (double y : {-0.45, 0.0, 0.2, 0.45}) {
      const Eigen::Vector2d back = lens.undistort(lens.distort({x, y}));
      CHECK((back - Eigen::Vector2d(x, y)).norm() < 1e-10);
    }
  }
  CHECK(PlumbBob{}.undistort({0.3, 0.1}) == Eigen::Vector2d(0.3, 0.1));
}

TEST_CASE("camera_info with and without distortion") {
  const CameraInfo info = parseCameraInfo(kInfo, "info.yaml");
  CHECK(info.name == "depth_camera");
  CHECK(info.width == 640);
  CHECK(info.height == 480);
  CHECK(info.intrinsics.fx == 570.3);
  CHECK(info.intrinsics.fy == 571.2);
  CHECK(info.intrinsics.cx == 319.5);
  CHECK(info.intrinsics.cy == 240.5);
  CHECK(info.distortion.k1 == -0.28);
  CHECK(info.distortion.k2 == 0.07);
  CHECK(info.distortion.p1 == 0.001);
  CHECK(info.distortion.p2 == -0.0005);
  CHECK(info.distortion.k3 == 0.01);
  const CameraInfo ideal = parseCameraInfo(
      replaced(kInfo, "[-0.28, 0.07, 0.001, -0.0005, 0.01]", "[0, 0, 0, 0, 0]"), "info.yaml");
  CHECK(ideal.distortion.isZero());
  // No distortion at all (some drivers leave both keys out).
  std::string bare = kInfo.substr(0, kInfo.find("distortion_model"));
  CHECK(parseCameraInfo(bare, "bare.yaml").distortion.isZero());
}

TEST_CASE("A camera file takes its intrinsics from camera_info and undoes the distortion") {
  const std::string dir = folder();
  std::ofstream(dir + "/depth_info.yaml") << kInfo;
  std::ofstream(dir + "/cam.yaml") << "intrinsics_file: depth_info.yaml\ndepth_scale: 0.001\n"
                                   << kPose;
  const CameraModel cam = loadCamera(dir + "/cam.yaml");
  CHECK(cam.width == 640);
  CHECK(cam.intrinsics.fx == 570.3);
  CHECK(cam.distortion.k1 == -0.28);
  // The pixel where the lens images the ray (0.3, -0.2, 1) (distorted by hand above) sees it.
  const double u = 570.3 * 0.289166491 + 319.5, v = 571.2 * -0.192690994 + 240.5;
  const Eigen::Vector3d ray = cam.rayInCamera(u, v);
  CHECK(ray.x() == Approx(0.3).margin(1e-8));
  CHECK(ray.y() == Approx(-0.2).margin(1e-8));
  double pu = 0, pv = 0, depth = 0;
  REQUIRE(cam.project(cam.backProject(u, v, 1.1), &pu, &pv, &depth));
  CHECK(pu == Approx(u).margin(1e-6));
  CHECK(pv == Approx(v).margin(1e-6));
  CHECK(depth == Approx(1.1));
  // width and height may be given too, and must agree.
  std::ofstream(dir + "/cam2.yaml") << "width: 640\nheight: 400\nintrinsics_file: depth_info.yaml\n"
                                    << kPose;
  CHECK_THROWS_WITH(loadCamera(dir + "/cam2.yaml"),
                    Catch::Contains("cam2.yaml: height: 400 disagrees with"));
  std::ofstream(dir + "/cam3.yaml") << "intrinsics_file: missing.yaml\n" << kPose;
  CHECK_THROWS_WITH(loadCamera(dir + "/cam3.yaml"),
                    Catch::Contains("cam3.yaml: intrinsics_file: cannot open"));
  std::ofstream(dir + "/cam4.yaml")
      << "intrinsics_file: depth_info.yaml\nintrinsics: {fx: 1, fy: 1, cx: 0, cy: 0}\n"
      << kPose;
  CHECK_THROWS_WITH(loadCamera(dir + "/cam4.yaml"), Catch::Contains("not both"));
  std::ofstream(dir + "/bad_info.yaml") << replaced(kInfo, "570.3, 0, 319.5", ".nan, 0, 319.5");
  std::ofstream(dir + "/cam5.yaml") << "intrinsics_file: bad_info.yaml\n" << kPose;
  CHECK_THROWS_WITH(loadCamera(dir + "/cam5.yaml"),
                    Catch::Contains("bad_info.yaml: camera_matrix.data[0]"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("Bad camera_info files are one-line InputErrors naming the file and key") {
  CHECK_THAT(infoError(kInfo + "binning_x: 0\n"),
             Catch::Contains("info.yaml") && Catch::Contains("binning_x: unknown key"));
  CHECK_THAT(infoError(replaced(kInfo, "plumb_bob", "equidistant")),
             Catch::Contains("distortion_model") && Catch::Contains("equidistant"));
  CHECK_THAT(infoError(replaced(kInfo, "cols: 5", "cols: 4")),
             Catch::Contains("distortion_coefficients"));
  // Two numbers where cols says 5: reported against the declared 5 (it said "expected 1x2,
  // got 1x5", the sizes swapped).
  CHECK_THAT(infoError(replaced(kInfo, "0.07, 0.001, -0.0005, 0.01]", "0.07]")),
             Catch::Contains("distortion_coefficients.data") && Catch::Contains("5 numbers"));
  CHECK_THAT(infoError(replaced(kInfo, "-0.28, 0.07", ".nan, 0.07")),
             Catch::Contains("distortion_coefficients.data[0]"));
  CHECK_THAT(infoError(replaced(kInfo, "570.3, 0, 319.5, 0, 571.2", "570.3, 2, 319.5, 0, 571.2")),
             Catch::Contains("camera_matrix") && Catch::Contains("skew"));
  CHECK_THAT(infoError(replaced(kInfo, "data: [1, 0, 0, 0, 1, 0, 0, 0, 1]",
                                "data: [0, 1, 0, 1, 0, 0, 0, 0, 1]")),
             Catch::Contains("rectification_matrix"));
  CHECK_THAT(infoError(replaced(kInfo, "image_width: 640", "image_width: -3")),
             Catch::Contains("image_width"));
  CHECK_THAT(infoError("image_width: [\n"), Catch::Contains("info.yaml"));
  CHECK_THROWS_WITH(loadCameraInfo("/nonexistent/info.yaml"),
                    Catch::Contains("/nonexistent/info.yaml"));
}
