// `cgrasp render-depth`: a synthetic overhead depth view of a scene file, its objects
// extruded into prisms, so that `cgrasp detect` can be tried end to end without a sensor.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/SceneScript.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

namespace {

struct RenderOptionsCli {
  std::string scene, script, camera, out, rgb_out;
  double height = 0.1;
  std::vector<std::string> object_heights;
  double noise = 0.0;
  double dropout = 0.0;
  std::uint64_t seed = 1;
  bool json = false;
  bool with_arm = false;
};

/// Parses "ID=H" values of --object-height.
std::map<std::string, double> objectHeights(const std::vector<std::string>& values,
                                            const Scene& scene) {
  std::map<std::string, double> out;
  for (const std::string& v : values) {
    const size_t eq = v.rfind('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--object-height: expected ID=HEIGHT, got '" + v + "'");
    }
    const std::string id = v.substr(0, eq);
    if (scene.objectIndex(id) < 0) {
      throw InputError("--object-height: " + scene.source + " has no object '" + id + "'");
    }
    double h = 0.0;
    size_t used = 0;
    try {
      h = std::stod(v.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v.size() - eq - 1 || !(h > 0.0) || !std::isfinite(h)) {
      throw InputError("--object-height: expected a positive height in metres in '" + v + "'");
    }
    out[id] = h;
  }
  return out;
}

std::vector<perception::Prism> scenePrisms(const Scene& scene, const RenderOptionsCli& o) {
  const std::map<std::string, double> heights = objectHeights(o.object_heights, scene);
  std::vector<perception::Prism> out;
  for (const SceneObject& obj : scene.objects) {
    const auto it = heights.find(obj.id);
    out.push_back({obj, it == heights.end() ? o.height : it->second});
  }
  return out;
}

/// --script: the script's frames as frame_000.png, ... in the folder --out.
int renderScript(const RenderOptionsCli& o, const perception::CameraModel& camera,
                 const perception::RenderOptions& ro) {
  using namespace perception;
  const SceneScript script = loadSceneScript(o.script);
  std::error_code error;
  std::filesystem::create_directories(o.out, error);
  if (!std::filesystem::is_directory(o.out))
    throw InputError("--out: cannot make the folder " + o.out);
  const int n = script.frameCount();
  for (int i = 0; i < n; ++i) {
    const Scene scene = script.at(i * script.period);
    RenderedView view = renderView(camera, scenePrisms(scene, o), ro);
    if (o.with_arm) drawArm(view.depth, camera, scene.arm, scene.start);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", i);
    writeDepthImage((std::filesystem::path(o.out) / name).string(), view.depth, camera.depth_scale);
  }
  if (o.json) {
    printJson({{"out", o.out}, {"frames", n}, {"period", script.period}});
  } else {
    std::cout << "wrote " << n << " frames, one every " << script.period << " s, to " << o.out
              << "\n";
  }
  return kSolved;
}

int runRender(const RenderOptionsCli& o) {
  using namespace perception;
  if (o.scene.empty() == o.script.empty()) throw InputError("give one of --scene and --script");
  const CameraModel camera = loadCamera(o.camera);
  if (!(o.height > 0.0) || !std::isfinite(o.height)) {
    throw InputError("--height: must be a positive height in metres");
  }
  if (!(o.noise >= 0.0) || !std::isfinite(o.noise))
    throw InputError("--noise: must not be negative");
  if (!(o.dropout >= 0.0 && o.dropout <= 1.0)) throw InputError("--dropout: must be in [0, 1]");
  RenderOptions ro;
  ro.noise_sigma = o.noise;
  ro.dropout = o.dropout;
  ro.seed = o.seed;
  if (!o.script.empty()) return renderScript(o, camera, ro);
  const Scene scene = loadScene(o.scene);
  const std::vector<Prism> prisms = scenePrisms(scene, o);
  RenderedView view = renderView(camera, prisms, ro);
  if (o.with_arm) drawArm(view.depth, camera, scene.arm, scene.start);
  writeDepthImage(o.out, view.depth, camera.depth_scale);
  if (!o.rgb_out.empty()) writeColorImage(o.rgb_out, view.color);

  nlohmann::json objects = nlohmann::json::array();
  for (const Prism& p : prisms) objects.push_back({{"id", p.footprint.id}, {"height", p.height}});
  const nlohmann::json out = {
      {"depth", o.out},
      {"rgb", o.rgb_out.empty() ? nlohmann::json() : nlohmann::json(o.rgb_out)},
      {"width", view.depth.width},
      {"height", view.depth.height},
      {"valid_pixels", view.depth.validCount()},
      {"objects", objects}};
  if (o.json) {
    printJson(out);
  } else {
    std::cout << "wrote " << o.out << " (" << view.depth.width << "x" << view.depth.height << ", "
              << view.depth.validCount() << " pixels with depth, " << prisms.size()
              << " objects)\n";
  }
  return kSolved;
}

void addRenderDepthCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<RenderOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "render-depth", "Render a synthetic depth image of a scene file's objects as prisms");
  cmd->add_option("--scene", o->scene, "Scene file (CONVENTIONS §6)");
  cmd->add_option("--script", o->script,
                  "Scene script (moving objects, docs/RUN.md): write its frame sequence to the "
                  "folder --out");
  cmd->add_option("--camera", o->camera, "Camera file")->required();
  cmd->add_option("--out", o->out,
                  "Depth image to write: .png or .pgm (16-bit), or .pfm (float m); with "
                  "--script a folder")
      ->required();
  cmd->add_option("--rgb-out", o->rgb_out,
                  "Also write the registered colour image (.ppm: PPM, else PNG)");
  cmd->add_option("--height", o->height, "Height of every object, m")->capture_default_str();
  cmd->add_option("--object-height", o->object_heights, "Height of one object: ID=HEIGHT (m)");
  cmd->add_option("--noise", o->noise, "Gaussian depth noise, m (standard deviation)")
      ->capture_default_str();
  cmd->add_option("--dropout", o->dropout, "Fraction of pixels without a reading")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Noise seed")->capture_default_str()->check(seedValidator());
  cmd->add_flag("--with-arm", o->with_arm,
                "Draw the arm at the scene's start too (its tubes lie on the table)");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runRender(*o); });
}

const CommandRegistration registration(45, addRenderDepthCommand);
}  // namespace

}  // namespace cgrasp::cli
