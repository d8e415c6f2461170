#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/perception/ConvexHull.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "support/TempFiles.h"

using namespace cgrasp;
using namespace cgrasp::perception;
using Eigen::Vector2d;

namespace {

const std::string kData = std::string(CGRASP_SOURCE_DIR) + "/data";

CameraModel kinect() {
  return loadCamera(kData + "/cameras/kinect_overhead.yaml");
}

/// The example scene's objects at distinct heights.
std::vector<Prism> examplePrisms() {
  const Scene scene = loadScene(kData + "/scenes/example.yaml");
  std::vector<Prism> prisms;
  const double heights[] = {0.12, 0.15, 0.08};
  for (size_t i = 0; i < scene.objects.size(); ++i)
    prisms.push_back({scene.objects[i], heights[i]});
  return prisms;
}

/// What an overhead camera can recover: the convex hull of the footprint (a circle as a
/// 720-gon, within 0.2 um of the true circle for these radii).
std::vector<Vector2d> groundTruthHull(const SceneObject& o) {
  if (o.kind != SceneObject::Kind::Circle) return convexHull(o.outline());
  std::vector<Vector2d> c;
  for (int i = 0; i < 720; ++i) {
    const double a = i * 3.141592653589793 / 360.0;
    c.push_back(o.center + o.radius * Vector2d(std::cos(a), std::sin(a)));
  }
  return c;
}

Vector2d outlineCentroid(const std::vector<Vector2d>& p) {
  const double area = signedArea(p);
  Vector2d c = Vector2d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vector2d& a = p[i];
    const Vector2d& b = p[(i + 1) % p.size()];
    c += (a + b) * (a.x() * b.y() - b.x() * a.y());
  }
  return c / (6.0 * area);
}

bool fullyInView(const CameraModel& cam, const Prism& p) {
  std::vector<Vector2d> outline = groundTruthHull(p.footprint);
  for (const Vector2d& v : outline) {
    for (double y : {0.0, p.height}) {
      double u = 0, w = 0, d = 0;
      if (!cam.project({v.x(), y, v.y()}, &u, &w, &d)) return false;
      if (u < 0 || w < 0 || u > cam.width - 1 || w > cam.height - 1) return false;
    }
  }
  return true;
}

struct Match {
  const DetectedObject* detected = nullptr;
  double hausdorff = 0.0;
};

/// Pairs every prism with the detection nearest its centroid, requiring a one-to-one match.
std::vector<Match> match(const std::vector<Prism>& truth, const DetectionResult& r) {
  std::vector<Match> out;
  std::set<const DetectedObject*> used;
  for (const Prism& p : truth) {
    const auto gt = groundTruthHull(p.footprint);
    const Vector2d c = outlineCentroid(gt);
    const DetectedObject* best = nullptr;
    for (const DetectedObject& d : r.objects) {
      if (!best || (d.centroid - c).norm() < (best->centroid - c).norm()) best = &d;
    }
    REQUIRE(best != nullptr);
    CHECK(used.insert(best).second);
    out.push_back({best, hausdorffDistance(best->outline, gt)});
  }
  return out;
}

void requireMatches(const std::vector<Prism>& truth, const DetectionResult& r, double tolerance,
                    double height_tolerance) {
  REQUIRE(r.table.found);
  REQUIRE(r.objects.size() == truth.size());
  const auto matches = match(truth, r);
  for (size_t i = 0; i < truth.size(); ++i) {
    INFO("object " << truth[i].footprint.id << " detected as " << matches[i].detected->id);
    CHECK(matches[i].hausdorff < tolerance);
    CHECK(matches[i].detected->height == Approx(truth[i].height).margin(height_tolerance));
    CHECK(signedArea(matches[i].detected->outline) > 0.0);
  }
}

}  // namespace

TEST_CASE("Rendered example scene: outlines within a few mm, heights, ids by distance") {
  const CameraModel cam = kinect();
  const auto truth = examplePrisms();
  const DepthImage depth = renderDepth(cam, truth);
  for (TableModel model : {TableModel::Ransac, TableModel::Calibrated}) {
    DetectionOptions o;
    o.table = model;
    const DetectionResult r = detectObjects(depth, cam, o);
    requireMatches(truth, r, 0.005, 0.002);
    CHECK(r.table.plane.normal.y() == Approx(1.0).margin(1e-6));
    CHECK(r.table.plane.offset == Approx(0.0).margin(1e-4));
    CHECK(r.valid_pixels == 640 * 480);
    // Ids rank by distance from the base: the can (0.46 m), the box (0.79 m), the crate.
    const auto m = match(truth, r);
    CHECK(m[1].detected->id == "object_1");
    CHECK(m[0].detected->id == "object_2");
    CHECK(m[2].detected->id == "object_3");
    for (size_t i = 1; i < r.objects.size(); ++i) {
      CHECK(r.objects[i - 1].centroid.norm() <= r.objects[i].centroid.norm());
    }
    CHECK(r.timing.total > 0.0);
    CHECK(r.timing.total >= r.timing.back_projection + r.timing.table_plane);
  }
}

TEST_CASE("The 16-bit millimetre round trip and depth noise with dropout stay within 1 cm") {
  const CameraModel cam = kinect();
  const auto truth = examplePrisms();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("cgrasp_noisy_depth_" + std::to_string(getpid()) + ".pgm"))
                               .string();
  cgrasp::test::removeAtExit(path);
  RenderOptions ro;
  ro.noise_sigma = 0.003;
  ro.dropout = 0.15;
  ro.seed = 42;
  writeDepthPgm(path, renderDepth(cam, truth, ro), cam.depth_scale);
  const DepthImage depth = readDepthImage(path, cam.depth_scale);
  CHECK(depth.validCount() == Approx(0.85 * 640 * 480).epsilon(0.01));
  const DetectionResult r = detectObjects(depth, cam);
  requireMatches(truth, r, 0.01, 0.002);
  CHECK(r.table.rms == Approx(0.003).margin(0.0008));
  // A thousand noisy table points clear 1 cm but none of their clusters is an object.
  CHECK(r.rejected_clusters > 0);

  // Same input, same answer.
  const DetectionResult again = detectObjects(depth, cam);
  REQUIRE(again.objects.size() == r.objects.size());
  for (size_t i = 0; i < r.objects.size(); ++i) {
    CHECK(again.objects[i].outline == r.objects[i].outline);
    CHECK(again.objects[i].id == r.objects[i].id);
  }
}

TEST_CASE("An empty table yields no objects, with or without noise") {
  const CameraModel cam = kinect();
  RenderOptions ro;
  for (double sigma : {0.0, 0.003}) {
    ro.noise_sigma = sigma;
    const DetectionResult r = detectObjects(renderDepth(cam, {}, ro), cam);
    CHECK(r.table.found);
    CHECK(r.objects.empty());
  }
  // Nothing in view at all: no table, no objects.
  ro.noise_sigma = 0.0;
  ro.table_max = Eigen::Vector2d(-5.0, -5.0);
  const DetectionResult none = detectObjects(renderDepth(cam, {}, ro), cam);
  CHECK_FALSE(none.table.found);
  CHECK(none.objects.empty());
  CHECK(none.valid_pixels == 0);
}

TEST_CASE("RANSAC absorbs a camera mounted 3 cm lower than calibrated; y = 0 does not") {
  CameraModel real = kinect();
  // Oblique: from the -x side of the table, 32 degrees off vertical.
  const Eigen::Vector3d eye(-0.7, 1.1, 0.7);
  real.translation = eye;
  real.rotation = lookAtRotation(eye, {0.0, 0.0, 0.7}, {0.0, 1.0, 0.0});
  const std::vector<Prism> truth = examplePrisms();
  for (const Prism& p : truth) REQUIRE(fullyInView(real, p));
  RenderOptions ro;
  ro.noise_sigma = 0.002;
  const DepthImage depth = renderDepth(real, truth, ro);
  CameraModel believed = real;
  believed.translation.y() += 0.03;
  const DetectionResult r = detectObjects(depth, believed);
  // The oblique view sees sides and loses a sliver of each top to perspective: 1 cm holds.
  requireMatches(truth, r, 0.01, 0.003);
  CHECK(r.table.plane.offset == Approx(-0.03).margin(0.002));

  DetectionOptions calibrated;
  calibrated.table = TableModel::Calibrated;
  const DetectionResult wrong = detectObjects(depth, believed, calibrated);
  CHECK(wrong.table.inliers < r.table.inliers / 10);
  CHECK(wrong.objects.size() == 1);  // the whole table is "above" y = 0
}

TEST_CASE("Shapes: a non-convex object gives its hull; close, tiny and flat objects") {
  const CameraModel cam = kinect();
  const SceneObject ell = SceneObject::makePolygon(
      "ell", {{-0.4, 0.5}, {-0.2, 0.5}, {-0.2, 0.56}, {-0.34, 0.56}, {-0.34, 0.7}, {-0.4, 0.7}});
  const SceneObject left = SceneObject::makeBox("left", {0.1, 0.5}, {0.08, 0.08}, 0.4);
  const SceneObject right = SceneObject::makeBox("right", {0.21, 0.5}, {0.08, 0.08}, 0.0);
  const SceneObject tiny = SceneObject::makeBox("tiny", {0.0, 1.0}, {0.01, 0.01}, 0.0);
  const SceneObject flat = SceneObject::makeCircle("flat", {0.4, 1.0}, 0.06);
  const std::vector<Prism> truth = {{ell, 0.05}, {left, 0.1}, {right, 0.03}};
  std::vector<Prism> all = truth;
  all.push_back({tiny, 0.05});
  all.push_back({flat, 0.005});
  const DetectionResult r = detectObjects(renderDepth(cam, all), cam);
  requireMatches(truth, r, 0.005, 0.002);
  CHECK(r.rejected_clusters >= 1);  // the 1 cm^2 box is below the 2 cm^2 minimum
  DetectionOptions low;
  low.min_height = 0.003;
  low.min_cluster_area = 5e-5;
  low.depth_noise = 0.0;  // a noise-free render: no quantisation floor under the 5 mm disc
  CHECK(detectObjects(renderDepth(cam, all), cam, low).objects.size() == 5);
}

TEST_CASE("Colour from a registered RGB image, region of interest, simplification") {
  const CameraModel cam = kinect();
  const auto truth = examplePrisms();
  const RenderedView view = renderView(cam, truth);
  const DetectionResult r = detectObjects(view.depth, cam, {}, &view.color);
  REQUIRE(r.objects.size() == 3);
  const auto m = match(truth, r);
  for (size_t i = 0; i < truth.size(); ++i) {
    REQUIRE(m[i].detected->has_color);
    // Between the side shade (3/4) and the top colour, channel by channel.
    const auto c = objectColor(i);
    for (int ch = 0; ch < 3; ++ch) {
      const double seen = m[i].detected->color[ch] * 255.0;
      CHECK(seen >= 0.75 * c[static_cast<size_t>(ch)] - 1.0);
      CHECK(seen <= c[static_cast<size_t>(ch)] + 1e-9);
    }
  }
  DetectionOptions roi;
  roi.roi_min = {0.0, 0.0};  // keeps the box and the crate, drops the can at x < 0
  roi.roi_max = {1.0, 1.5};
  CHECK(detectObjects(view.depth, cam, roi).objects.size() == 2);

  DetectionOptions raw;
  raw.simplify_tolerance = 0.0;
  const DetectionResult full = detectObjects(view.depth, cam, raw);
  for (size_t i = 0; i < full.objects.size(); ++i) {
    CHECK(full.objects[i].outline.size() >= r.objects[i].outline.size());
    CHECK(hausdorffDistance(full.objects[i].outline, r.objects[i].outline) <= 0.002 + 1e-9);
  }
}

TEST_CASE("Detections become a valid scene that writes and reads back") {
  const CameraModel cam = kinect();
  const DetectionResult r = detectObjects(renderDepth(cam, examplePrisms()), cam);
  Scene scene(loadArm("octarm"));
  scene.source = "detected";
  scene.objects = toSceneObjects(r);
  scene.target = scene.objects.at(1).id;
  REQUIRE_NOTHROW(validateScene(scene));
  const std::string text = sceneToYaml(scene, "octarm", "detected by test");
  const Scene back = parseScene(text, "back", ".");
  REQUIRE(back.objects.size() == scene.objects.size());
  CHECK(back.target == scene.target);
  for (size_t i = 0; i < back.objects.size(); ++i) {
    CHECK(back.objects[i].id == scene.objects[i].id);
    CHECK(hausdorffDistance(back.objects[i].polygon, scene.objects[i].polygon) < 1e-6);
  }
}

TEST_CASE("Mismatched images and bad options are InputErrors") {
  const CameraModel cam = kinect();
  const DepthImage small(320, 240);
  CHECK_THROWS_WITH(detectObjects(small, cam),
                    Catch::Contains("320x240") && Catch::Contains("kinect_overhead.yaml"));
  const DepthImage depth(640, 480);
  const RgbImage rgb(320, 240);
  CHECK_THROWS_AS(detectObjects(depth, cam, {}, &rgb), InputError);
  DetectionOptions o;
  o.min_height = 0.0;
  CHECK_THROWS_WITH(detectObjects(depth, cam, o), Catch::Contains("min_height"));
  o = {};
  o.cell_size = -1;
  CHECK_THROWS_WITH(detectObjects(depth, cam, o), Catch::Contains("cell_size"));
  CHECK_THROWS_WITH(renderDepth(cam, {{SceneObject::makeCircle("c", {0, 1}, 0.1), -0.1}}),
                    Catch::Contains("'c'") && Catch::Contains("height"));
}

TEST_CASE("An oblique view 60 degrees off the table normal still gives one object per object") {
  CameraModel cam = kinect();
  // 1.5 m from the workspace centre, 60 degrees off vertical, looking along +z.
  const Eigen::Vector3d target(0.1, 0.0, 0.7);
  const double off = 60.0 * 3.141592653589793 / 180.0;
  cam.translation = target + 1.5 * Eigen::Vector3d(0.0, std::cos(off), -std::sin(off));
  cam.rotation = lookAtRotation(cam.translation, target, {0.0, 1.0, 0.0});
  const std::vector<Prism> truth = examplePrisms();
  for (const Prism& p : truth) REQUIRE(fullyInView(cam, p));
  RenderOptions ro;
  ro.noise_sigma = 0.002;
  ro.dropout = 0.05;
  const DetectionResult r = detectObjects(renderDepth(cam, truth, ro), cam);
  // A pixel covers about 1.5 / 525 / cos(60) = 6 mm of table here: 1.5 cm holds.
  requireMatches(truth, r, 0.015, 0.004);
  for (const DetectedObject& d : r.objects) CHECK_FALSE(d.truncated);
}

TEST_CASE("An object cut by the image border is reported truncated; the others are not") {
  const CameraModel cam = kinect();  // sees x in [-0.73, 0.73] on the table
  const SceneObject cut = SceneObject::makeBox("cut", {0.72, 0.7}, {0.12, 0.12}, 0.0);
  const SceneObject whole = SceneObject::makeBox("whole", {0.0, 0.7}, {0.12, 0.12}, 0.0);
  const DetectionResult r = detectObjects(renderDepth(cam, {{cut, 0.1}, {whole, 0.1}}), cam);
  REQUIRE(r.objects.size() == 2);
  for (const DetectedObject& d : r.objects) {
    const bool is_cut = d.centroid.x() > 0.3;
    INFO(d.id << " at x = " << d.centroid.x());
    CHECK(d.truncated == is_cut);
  }
}

TEST_CASE("Two boxes that touch are one object; a box behind a taller one stays apart") {
  CameraModel cam = kinect();
  const Eigen::Vector3d target(0.0, 0.0, 0.7);
  cam.translation = Eigen::Vector3d(0.0, 0.8, 0.0);
  cam.rotation = lookAtRotation(cam.translation, target, {0.0, 1.0, 0.0});
  // Touching in the footprint: one grasp target, though the image sees a step between them.
  const SceneObject a = SceneObject::makeBox("a", {0.0, 0.65}, {0.1, 0.1}, 0.0);
  const SceneObject b = SceneObject::makeBox("b", {0.0, 0.751}, {0.1, 0.1}, 0.0);
  CHECK(detectObjects(renderDepth(cam, {{a, 0.05}, {b, 0.15}}), cam).objects.size() == 1);
  // 4 cm apart, the nearer one taller: two objects, however the far one is hidden.
  const SceneObject c = SceneObject::makeBox("c", {0.0, 0.79}, {0.1, 0.1}, 0.0);
  CHECK(detectObjects(renderDepth(cam, {{a, 0.15}, {c, 0.05}}), cam).objects.size() == 2);
}

TEST_CASE("Views from 0.6 to 2 m and 0 to 60 degrees off the normal: each object found once") {
  const SceneObject box = SceneObject::makeBox("box", {-0.07, 0.68}, {0.08, 0.06}, 0.3);
  const SceneObject can = SceneObject::makeCircle("can", {0.08, 0.72}, 0.04);
  const std::vector<Prism> truth = {{box, 0.12}, {can, 0.09}};
  const Eigen::Vector3d target(0.0, 0.0, 0.7);
  for (double distance : {0.6, 1.0, 2.0}) {
    for (double degrees : {0.0, 30.0, 60.0}) {
      CameraModel cam = kinect();
      cam.min_depth = 0.3;  // the box top is 0.48 m away in the nearest view: a near-range sensor
      const double off = degrees * 3.141592653589793 / 180.0;
      // From the side of the base, looking away from it; +x up the image when overhead.
      cam.translation = target + distance * Eigen::Vector3d(0.0, std::cos(off), -std::sin(off));
      const Eigen::Vector3d up =
          degrees == 0.0 ? Eigen::Vector3d(0.0, 0.0, 1.0) : Eigen::Vector3d(0.0, 1.0, 0.0);
      cam.rotation = lookAtRotation(cam.translation, target, up);
      for (const Prism& p : truth) REQUIRE(fullyInView(cam, p));
      RenderOptions ro;
      ro.noise_sigma = 0.0015 * distance * distance;  // a Kinect's noise grows with d^2
      ro.dropout = 0.03;
      INFO(distance << " m, " << degrees << " degrees");
      const DetectionResult r = detectObjects(renderDepth(cam, truth, ro), cam);
      // A pixel covers up to 2 / 525 / cos(60) = 8 mm of table at the farthest.
      requireMatches(truth, r, 0.004 + 0.006 * distance, 0.004 * distance);
    }
  }
}

TEST_CASE("Lens distortion undone: a view through a plumb_bob lens gives the same objects") {
  CameraModel cam = kinect();
  cam.distortion = {-0.25, 0.1, 0.001, -0.0015, 0.0};  // barrel, as wide-angle depth lenses
  const auto truth = examplePrisms();
  for (const Prism& p : truth) REQUIRE(fullyInView(cam, p));
  const DepthImage depth = renderDepth(cam, truth);  // rays through the distorting lens
  requireMatches(truth, detectObjects(depth, cam), 0.005, 0.002);
  // The same frame taken for an ideal pinhole puts the objects elsewhere.
  CameraModel pinhole = cam;
  pinhole.distortion = {};
  const DetectionResult wrong = detectObjects(depth, pinhole);
  double shift = 0.0;
  for (const auto& d : wrong.objects) {
    double nearest = 1e9;
    for (const auto& p : truth) {
      nearest =
          std::min(nearest, (d.centroid - outlineCentroid(groundTruthHull(p.footprint))).norm());
    }
    shift = std::max(shift, nearest);
  }
  CHECK(shift > 0.01);
}

TEST_CASE("A far table quantised as a Kinect quantises it yields no phantom objects") {
  CameraModel cam = kinect();
  const Eigen::Vector3d target(0.1, 0.0, 0.7);
  const double off = 60.0 * 3.141592653589793 / 180.0;
  cam.translation = target + 2.0 * Eigen::Vector3d(0.0, std::cos(off), -std::sin(off));
  cam.rotation = lookAtRotation(cam.translation, target, {0.0, 1.0, 0.0});
  cam.max_depth = 6.0;
  const std::vector<Prism> truth = examplePrisms();
  DepthImage depth = renderDepth(cam, truth);
  // Structured light measures disparity in whole steps, correlated over the matching window:
  // depth z reads c / round(c / z + e) with e one step's noise per 8x8 block, a step being
  // z^2 / c (2.85 mm at 1 m, 2.6 cm at 3 m, where this view's top rows look).
  const double c = 1.0 / 0.00285;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.7);
  std::vector<double> block(static_cast<size_t>((depth.width / 8) * (depth.height / 8)));
  for (double& e : block) e = noise(rng);
  int far = 0;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      double& z = depth.at(u, v);
      const double e = block[static_cast<size_t>((v / 8) * (depth.width / 8) + u / 8)];
      if (z > 0.0) z = c / std::round(c / z + e);
      far += z > 3.0 ? 1 : 0;
    }
  }
  REQUIRE(far > 10000);
  const DetectionResult r = detectObjects(depth, cam);
  requireMatches(truth, r, 0.025, 0.015);
  // Without the floor growing with depth, the far table's steps stand up as objects.
  DetectionOptions flat;
  flat.depth_noise = 0.0;
  CHECK(detectObjects(depth, cam, flat).objects.size() > truth.size());
}
