#include <catch2/catch.hpp>

#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/DepthRenderer.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {
const std::string kCamera = std::string(CGRASP_SOURCE_DIR) + "/data/cameras/kinect_overhead.yaml";

const std::string kValid = R"(width: 640
height: 480
intrinsics: {fx: 525.0, fy: 525.0, cx: 319.5, cy: 239.5}
extrinsics:
  translation: [0.0, 1.2, 0.7]
  rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
)";

std::string errorOf(const std::string& text) {
  try {
    parseCamera(text, "cam.yaml");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find('\n') == std::string::npos);
    return m;
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("The shipped Kinect camera looks straight down at the workspace") {
  const CameraModel c = loadCamera(kCamera);
  CHECK(c.width == 640);
  CHECK(c.height == 480);
  CHECK(c.intrinsics.fx == 525.0);
  CHECK(c.depth_scale == 0.001);
  CHECK(c.min_depth == 0.5);
  // The image centre sees the table point right under the camera, 1.2 m away.
  const Eigen::Vector3d centre = c.backProject(319.5, 239.5, 1.2);
  CHECK(centre.x() == Approx(0.0).margin(1e-12));
  CHECK(centre.y() == Approx(0.0).margin(1e-12));
  CHECK(centre.z() == Approx(0.7));
  // Columns along +x, rows along +z; the corners bound the documented coverage.
  const Eigen::Vector3d first = c.backProject(0, 0, 1.2), last = c.backProject(639, 479, 1.2);
  CHECK(first.x() == Approx(-0.73).margin(0.005));
  CHECK(first.z() == Approx(0.152).margin(0.005));
  CHECK(last.x() == Approx(0.73).margin(0.005));
  CHECK(last.z() == Approx(1.248).margin(0.005));
}

TEST_CASE("project inverts backProject") {
  CameraModel c = loadCamera(kCamera);
  c.rotation = lookAtRotation({0.3, 1.0, -0.2}, {0.0, 0.0, 0.7}, {0.0, 0.0, -1.0});
  c.translation = {0.3, 1.0, -0.2};
  for (const auto& [u, v, d] : {std::tuple{10.0, 20.0, 1.0}, std::tuple{600.5, 470.0, 2.5}}) {
    double pu = 0, pv = 0, pd = 0;
    REQUIRE(c.project(c.backProject(u, v, d), &pu, &pv, &pd));
    CHECK(pu == Approx(u));
    CHECK(pv == Approx(v));
    CHECK(pd == Approx(d));
  }
  double pu = 0, pv = 0, pd = 0;
  CHECK_FALSE(c.project(c.translation - c.rotation.col(2), &pu, &pv, &pd));  // behind
}

TEST_CASE("look_at gives the same pose as the explicit rotation") {
  const CameraModel a = parseCamera(kValid, "a");
  const CameraModel b = parseCamera(replaced(kValid, "rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]",
                                             "look_at: {target: [0.0, 0.0, 0.7], up: [0, 0, -1]}"),
                                    "b");
  CHECK((a.rotation - b.rotation).cwiseAbs().maxCoeff() < 1e-12);
  // Defaults of the optional keys.
  CHECK(a.depth_scale == 0.001);
  CHECK(a.min_depth == 0.0);
  CHECK(std::isinf(a.max_depth));
}

TEST_CASE("Bad camera files are InputErrors naming the file and key") {
  CHECK_THAT(errorOf(kValid + "distortion: [0, 0]\n"),
             Catch::Contains("cam.yaml") && Catch::Contains("distortion: unknown key"));
  CHECK_THAT(errorOf(replaced(kValid, "cy: 239.5", "cy: 239.5, skew: 0")),
             Catch::Contains("intrinsics.skew: unknown key"));
  CHECK_THAT(errorOf(replaced(kValid, "fx: 525.0", "fx: -1")), Catch::Contains("intrinsics.fx"));
  // A focal length in metres (a unit slip) was blamed on the depth frame: no table found.
  // 640 px at 0.0036 is a 180-degree view, at 1e5 px a third of a degree.
  CHECK_THAT(
      errorOf(replaced(kValid, "fx: 525.0", "fx: 0.0036")),
      Catch::Contains("intrinsics.fx: 0.0036 px over 640 px") && Catch::Contains("1 to 175"));
  CHECK_THAT(errorOf(replaced(kValid, "fy: 525.0", "fy: 1e5")),
             Catch::Contains("intrinsics.fy") && Catch::Contains("field of view"));
  CHECK_NOTHROW(parseCamera(replaced(kValid, "fx: 525.0", "fx: 100"), "cam.yaml"));  // 145 deg
  CHECK_THAT(errorOf(replaced(kValid, "fy: 525.0", "fy: abc")),
             Catch::Contains("intrinsics.fy: expected a number, got 'abc'"));
  CHECK_THAT(errorOf(replaced(kValid, "width: 640\n", "")), Catch::Contains("width: missing"));
  CHECK_THAT(errorOf(replaced(kValid, "width: 640", "width: 6.5")), Catch::Contains("width"));
  CHECK_THAT(errorOf(replaced(kValid, "[0, 0, -1], [0, 1, 0]", "[0, 0, -1], [0, 2, 0]")),
             Catch::Contains("extrinsics.rotation: not orthonormal"));
  CHECK_THAT(errorOf(replaced(kValid, "[0, 0, -1], [0, 1, 0]", "[0, 0, 1], [0, 1, 0]")),
             Catch::Contains("extrinsics.rotation") && Catch::Contains("reflection"));
  CHECK_THAT(errorOf(replaced(kValid, "[0, 1, 0]]", "[0, 1]]")),
             Catch::Contains("extrinsics.rotation[2]: expected 3 numbers"));
  CHECK_THAT(errorOf(replaced(kValid, "translation: [0.0, 1.2, 0.7]", "translation: [0, 1]")),
             Catch::Contains("extrinsics.translation: expected [x, y, z]"));
  CHECK_THAT(errorOf(replaced(kValid, "  rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]\n", "")),
             Catch::Contains("extrinsics: missing rotation"));
  CHECK_THAT(errorOf(replaced(kValid, "rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]",
                              "look_at: {target: [0, 0, 0.7], up: [0, 1, 0]}")),
             Catch::Contains("extrinsics.look_at") && Catch::Contains("parallel"));
  CHECK_THAT(errorOf(kValid + "depth_scale: 0\n"), Catch::Contains("depth_scale"));
  CHECK_THAT(errorOf(kValid + "depth_range: [2, 1]\n"), Catch::Contains("depth_range"));
  CHECK_THAT(errorOf("width: [640\n"), Catch::Contains("cam.yaml: malformed YAML at line"));
  CHECK_THAT(errorOf("- 1\n"), Catch::Contains("expected a mapping"));
  CHECK_THROWS_WITH(loadCamera("/nonexistent/cam.yaml"),
                    Catch::Contains("/nonexistent/cam.yaml: cannot open camera file"));
}

TEST_CASE("Depth of a table and a box under the overhead camera, computed by hand") {
  // The shipped camera looks straight down from 1.2 m (optical centre over (0, 0.7)), so a
  // depth along its axis is the height difference: 1.2 m for the table, 1.1 m for the top
  // of a 10 cm box. The box, 0.2 m wide and centred under the camera, spans
  // |x| <= 0.1 at depth 1.1, that is |u - 319.5| <= 0.1 / 1.1 * 525 = 47.73 px: column
  // 367 (47.5 px off) sees the top, column 368 (48.5 px) misses it, and its ray, widening
  // downwards, stays outside the box all the way to the table.
  const CameraModel cam =
      loadCamera(std::string(CGRASP_SOURCE_DIR) + "/data/cameras/kinect_overhead.yaml");
  const SceneObject box = SceneObject::makeBox("box", {0.0, 0.7}, {0.2, 0.2}, 0.0);
  const DepthImage empty = renderDepth(cam, {}, {});
  const DepthImage with_box = renderDepth(cam, {Prism{box, 0.1}}, {});
  for (int u : {0, 100, 319, 639})
    for (int v : {0, 239, 479}) CHECK(empty.at(u, v) == Approx(1.2).margin(1e-9));
  CHECK(with_box.at(319, 239) == Approx(1.1).margin(1e-9));
  CHECK(with_box.at(367, 239) == Approx(1.1).margin(1e-9));
  CHECK(with_box.at(368, 239) == Approx(1.2).margin(1e-9));
  CHECK(with_box.at(271, 239) == Approx(1.2).margin(1e-9));  // 48.5 px left of the axis
  CHECK(with_box.at(272, 239) == Approx(1.1).margin(1e-9));
  // Rows run along +z: row 239 - 47 sees the top, row 239 - 49 the table.
  CHECK(with_box.at(319, 192) == Approx(1.1).margin(1e-9));
  CHECK(with_box.at(319, 190) == Approx(1.2).margin(1e-9));
}

TEST_CASE("Depth of a table and a box under a camera 60 degrees off vertical, by hand") {
  // The camera 1 m above the origin looks at (0, 0, sqrt 3): 60 degrees off the table normal,
  // 2 m along its axis. Its axes: z = (0, -1, sqrt 3) / 2, image down y = (0, -sqrt 3, -1) / 2.
  // The ray of row v (column cx) is y_v Y + Z with y_v = (v - cy) / fy, and meets the plane
  // at height H where 1 - d (1 + sqrt(3) y_v) / 2 = H: d = 2 (1 - H) / (1 + sqrt(3) y_v).
  CameraModel cam;
  cam.translation = {0.0, 1.0, 0.0};
  const double s3 = std::sqrt(3.0);
  cam.rotation = lookAtRotation(cam.translation, {0.0, 0.0, s3}, {0.0, 1.0, 0.0});
  validateCamera(cam);
  CHECK(cam.rotation.col(2).isApprox(Eigen::Vector3d(0.0, -0.5, s3 / 2)));
  CHECK(cam.rotation.col(1).isApprox(Eigen::Vector3d(0.0, -s3 / 2, -0.5)));
  const DepthImage table = renderDepth(cam, {}, {});
  // Column 319.5 lies between pixels: columns 319 and 320 are 0.5 px off, which the depth
  // along the axis does not see (the table is level across the image's rows).
  for (int v : {0, 120, 239, 240, 344, 479}) {
    const double yv = (v - 239.5) / 525.0;
    CHECK(table.at(319, v) == Approx(2.0 / (1.0 + s3 * yv)).epsilon(1e-12));
  }
  // A 10 cm box, 0.2 m deep, centred on the axis's foot: the axis meets its front face
  // (z = sqrt 3 - 0.1) below the top; the ray of row v has z = d (sqrt 3 - y_v) / 2.
  const SceneObject box = SceneObject::makeBox("box", {0.0, s3}, {0.2, 0.2}, 0.0);
  const DepthImage with_box = renderDepth(cam, {Prism{box, 0.1}}, {});
  const double yv = 0.5 / 525.0;                        // row 240
  const double front = (s3 - 0.1) / (s3 / 2 - yv / 2);  // z of the ray: d (sqrt3/2 - yv/2)
  CHECK(with_box.at(319, 240) == Approx(front).epsilon(1e-12));
  CHECK(cam.backProject(319, 240, with_box.at(319, 240)).y() < 0.1);
}
