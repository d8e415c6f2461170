// `cgrasp detect`: objects on the table from a depth frame (paper, Sec. II-B), as
// outlines in the arm base frame, optionally written out as a planning scene (CONVENTIONS §6).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/perception/DetectionOverlay.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

namespace {

struct DetectOptions {
  std::string depth, camera, rgb, overlay;
  std::string plane = "ransac";
  double min_height = 0.01;
  double max_height = 1.0;
  double cell = 0.005;
  int min_points = 30;
  double min_area = 2e-4;
  double simplify = 0.002;
  double depth_noise = 0.0025;
  double depth_jump = 0.01;
  std::vector<double> roi;
  std::uint64_t seed = 1;
  bool json = false;
  std::string scene_out, arm = "octarm", target;
  double wrap = 1.0, squeeze = 0.0;
  std::vector<double> start_kappa, start_length;
};

nlohmann::json toJson3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/// The `arm:` reference a scene file needs: a built-in name as is, a file as an absolute path
/// (a scene resolves relative paths against its own folder, not the working directory).
std::string armReference(const std::string& arm) {
  const auto names = builtinArmNames();
  if (std::find(names.begin(), names.end(), arm) != names.end()) return arm;
  return std::filesystem::absolute(arm).lexically_normal().string();
}

int runDetect(const DetectOptions& o) {
  requireDistinctOutputs(
      {{"--overlay", o.overlay}, {"--scene-out", o.scene_out}},
      {{"depth image", o.depth}, {"camera file", o.camera}, {"colour image", o.rgb}});
  using namespace perception;
  const CameraModel camera = loadCamera(o.camera);
  const DepthImage depth = readDepthImage(o.depth, camera.depth_scale);
  if (depth.width != camera.width || depth.height != camera.height) {
    throw InputError(o.depth + ": image is " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height) + " but " + o.camera + " expects " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  RgbImage rgb;
  if (!o.rgb.empty()) {
    rgb = readColorImage(o.rgb);
    if (rgb.width != depth.width || rgb.height != depth.height) {
      throw InputError(o.rgb + ": image is " + std::to_string(rgb.width) + "x" +
                       std::to_string(rgb.height) + " but the depth image is " +
                       std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                       " (colour must be registered to depth)");
    }
  }
  DetectionOptions d;
  if (o.plane == "ransac") {
    d.table = TableModel::Ransac;
  } else if (o.plane == "calibrated") {
    d.table = TableModel::Calibrated;
  } else {
    throw InputError("--plane: expected 'ransac' or 'calibrated', got '" + o.plane + "'");
  }
  d.min_height = o.min_height;
  d.max_height = o.max_height;
  d.cell_size = o.cell;
  d.min_cluster_points = o.min_points;
  d.min_cluster_area = o.min_area;
  d.simplify_tolerance = o.simplify;
  d.depth_noise = o.depth_noise;
  d.depth_jump = o.depth_jump;
  d.ransac.seed = o.seed;
  if (!o.roi.empty()) {
    requireFinite(o.roi, "--roi");
    if (!(o.roi[0] < o.roi[1]) || !(o.roi[2] < o.roi[3])) {
      throw InputError("--roi: expected XMIN < XMAX and ZMIN < ZMAX");
    }
    d.roi_min = {o.roi[0], o.roi[2]};
    d.roi_max = {o.roi[1], o.roi[3]};
  }
  // Errors name the command-line options, not the library's fields.
  validateOptions(d, [](const std::string& field) -> std::string {
    static const std::map<std::string, std::string> options = {
        {"max_height", "--max-height"},
        {"min_height", "--min-height"},
        {"cell_size", "--cell"},
        {"min_cluster_points", "--min-points"},
        {"min_cluster_area", "--min-area"},
        {"simplify_tolerance", "--simplify"},
        {"depth_noise", "--depth-noise"},
        {"depth_jump", "--depth-jump"},
        {"roi", "--roi"}};
    const auto it = options.find(field);
    return it == options.end() ? "options." + field : it->second;
  });

  // The arm and start are checked before detection so that bad input never waits on it.
  std::unique_ptr<Scene> scene;
  if (!o.scene_out.empty()) {
    scene = std::make_unique<Scene>(loadArm(o.arm));
    if (o.start_kappa.empty() != o.start_length.empty()) {
      throw InputError("--start-kappa and --start-length: give both or neither");
    }
    if (!o.start_kappa.empty()) {
      scene->start = configurationFromOptions(scene->arm, o.start_kappa, o.start_length, {}, false,
                                              "--start-");
    }
    scene->wrap = o.wrap;
    scene->squeeze = o.squeeze;
  }

  const DetectionResult r = detectObjects(depth, camera, d, o.rgb.empty() ? nullptr : &rgb);

  nlohmann::json out;
  out["depth"] = o.depth;
  out["camera"] = o.camera;
  const Plane& p = r.table.plane;
  out["table"] = {
      {"model", o.plane},         {"found", r.table.found}, {"normal", toJson3(p.normal)},
      {"offset", p.offset},       {"tilt", p.tilt()},       {"inliers", r.table.inliers},
      {"points", r.table.points}, {"rms", r.table.rms}};
  nlohmann::json objects = nlohmann::json::array();
  for (const DetectedObject& obj : r.objects) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const Eigen::Vector2d& v : obj.outline) polygon.push_back(toJson(v));
    const ObjectCircle circle = minimumEnclosingCircle(obj.outline);
    nlohmann::json j = {{"id", obj.id},
                        {"polygon", polygon},
                        {"height", obj.height},
                        {"centroid", toJson(obj.centroid)},
                        {"area", obj.area},
                        {"points", obj.points},
                        {"truncated", obj.truncated},
                        {"circle", {{"center", toJson(circle.center)}, {"radius", circle.radius}}}};
    if (obj.has_color) j["color"] = toJson3(obj.color);
    objects.push_back(j);
  }
  out["objects"] = objects;
  out["valid_pixels"] = r.valid_pixels;
  out["above_table_points"] = r.above_table_points;
  out["rejected_clusters"] = r.rejected_clusters;
  const DetectionTiming& t = r.timing;
  out["timing"] = {{"table_plane", t.table_plane},
                   {"height_filter", t.height_filter},
                   {"clustering", t.clustering},
                   {"back_projection", t.back_projection},
                   {"merging", t.merging},
                   {"outlines", t.outlines},
                   {"total", t.total},
                   {"camera_setup", t.camera_setup}};
  if (!o.overlay.empty()) {
    std::vector<TableCircle> circles;
    for (const DetectedObject& obj : r.objects) {
      const ObjectCircle c = minimumEnclosingCircle(obj.outline);
      circles.push_back({c.center, c.radius});
    }
    writeColorImage(o.overlay, drawDetectionOverlay(depth, camera, r, circles));
    out["overlay"] = o.overlay;
  }

  int code = kSolved;
  std::string problem;
  if (!r.table.found) {
    code = kNoSolution;
    problem = o.depth + ": no table plane found (fewer than " +
              std::to_string(static_cast<int>(100 * d.ransac.min_inlier_fraction)) +
              "% of the points within " + std::to_string(d.ransac.threshold) +
              " m of a plane tilted at most " + std::to_string(d.ransac.max_tilt) + " rad)";
  } else if (scene) {
    scene->source = o.scene_out;
    scene->objects = toSceneObjects(r);
    scene->target = o.target.empty() && !r.objects.empty() ? r.objects.front().id : o.target;
    if (r.objects.empty()) {
      code = kNoSolution;
      problem = o.depth + ": no objects detected, so no scene to write";
    } else if (scene->objectIndex(scene->target) < 0) {
      code = kNoSolution;
      problem = "--target: no detected object has id '" + o.target + "' (detected " +
                r.objects.front().id + " to " + r.objects.back().id + ")";
    } else {
      validateScene(*scene);
      writeSceneFile(o.scene_out, *scene, armReference(o.arm),
                     "detected by cgrasp detect from " + o.depth + " with " + o.camera);
      loadScene(o.scene_out);  // what plan will read must parse back
      out["scene"] = o.scene_out;
      out["target"] = scene->target;
    }
  }

  if (o.json) {
    printJson(out);
  } else {
    std::cout << std::fixed << std::setprecision(4);
    if (r.table.found) {
      std::cout << "table (" << o.plane << "): normal [" << p.normal.transpose() << "], offset "
                << p.offset << " m, " << r.table.inliers << " inliers, rms " << r.table.rms
                << " m\n";
    }
    std::cout << r.objects.size() << " objects\n";
    for (const DetectedObject& obj : r.objects) {
      std::cout << "  " << obj.id << ": " << obj.outline.size() << " vertices, centroid ("
                << obj.centroid.x() << ", " << obj.centroid.y() << "), height " << obj.height
                << " m, area " << obj.area << " m^2\n";
    }
    std::cout << std::setprecision(1) << "detection took " << 1e3 * t.total << " ms\n";
    if (out.contains("overlay")) std::cout << "overlay written to " << o.overlay << '\n';
    if (out.contains("scene")) std::cout << "scene written to " << o.scene_out << '\n';
  }
  if (!problem.empty()) std::cerr << "cgrasp: " << problem << '\n';
  return code;
}

void addDetectCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Detect objects on the table in a depth image (polygon outlines)");
  cmd->add_option("--depth", o->depth,
                  "Depth image: 16-bit PNG or PGM (camera depth_scale), or PFM (m)")
      ->required();
  cmd->add_option("--camera", o->camera, "Camera file (intrinsics, pose in the base frame)")
      ->required();
  cmd->add_option("--rgb", o->rgb, "Registered colour image (PNG or PPM): mean colour per object");
  cmd->add_option("--overlay", o->overlay,
                  "Write the depth in false colour with the detections drawn on it (PNG)");
  cmd->add_option("--plane", o->plane, "Table plane: ransac (estimated) or calibrated (y = 0)")
      ->capture_default_str();
  cmd->add_option("--min-height", o->min_height, "Lowest object point above the table, m")
      ->capture_default_str();
  cmd->add_option("--max-height", o->max_height, "Highest object point above the table, m")
      ->capture_default_str();
  cmd->add_option("--cell", o->cell, "Clustering grid cell on the table, m")->capture_default_str();
  cmd->add_option("--min-points", o->min_points, "Fewest points in an object")
      ->capture_default_str();
  cmd->add_option("--min-area", o->min_area, "Smallest object footprint, m^2")
      ->capture_default_str();
  cmd->add_option("--simplify", o->simplify, "Outline simplification tolerance, m (0: none)")
      ->capture_default_str();
  cmd->add_option(
         "--depth-noise", o->depth_noise,
         "Depth noise at 1 m (grows with depth^2), m: raises the lowest object point far away")
      ->capture_default_str();
  cmd->add_option("--depth-jump", o->depth_jump,
                  "Depth step between image neighbours that separates surfaces, m (+ 0.02 d^2)")
      ->capture_default_str();
  cmd->add_option("--roi", o->roi, "Region of interest on the table: XMIN XMAX ZMIN ZMAX")
      ->expected(4);
  cmd->add_option("--seed", o->seed, "RANSAC seed")->capture_default_str()->check(seedValidator());
  cmd->add_flag("--json", o->json, "Print JSON");
  auto* scene_out =
      cmd->add_option("--scene-out", o->scene_out, "Write a planning scene with the objects");
  cmd->add_option("--arm", o->arm, "Scene arm: built-in name or arm file")
      ->capture_default_str()
      ->needs(scene_out);
  cmd->add_option("--target", o->target, "Scene target id (default: the nearest object)")
      ->needs(scene_out);
  cmd->add_option("--wrap", o->wrap, "Scene wrap coefficient")
      ->capture_default_str()
      ->needs(scene_out);
  cmd->add_option("--squeeze", o->squeeze, "Scene squeeze, m")
      ->capture_default_str()
      ->needs(scene_out);
  cmd->add_option("--start-kappa", o->start_kappa, "Scene start curvatures (default: mid-range)")
      ->needs(scene_out);
  cmd->add_option("--start-length", o->start_length, "Scene start lengths (default: mid-range)")
      ->needs(scene_out);
  bind(cmd, result, [o]() { return runDetect(*o); });
}

const CommandRegistration registration(40, addDetectCommand);
}  // namespace

}  // namespace cgrasp::cli
