#include <iostream>

#include "ArmDrawing.h"
#include "CliSupport.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::cli {

namespace {
struct DemoOptions {
  std::string svg = "demo.svg";
  bool json = false;
};

int runDemo(const DemoOptions& o) {
  const Arm arm = loadArm("octarm");
  SvgCanvas canvas(3, 1);
  const std::vector<Configuration> shapes = {{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}},
                                             {{2.0, 3.5, 8.0}, {0.35, 0.40, 0.50}},
                                             {{-1.5, 3.3, -4.0}, {0.42, 0.44, 0.535}}};
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < shapes.size(); ++i) {
    canvas.beginPanel(static_cast<int>(i), {0.0, 0.55}, 0.75,
                      "OctArm shape " + std::to_string(i + 1));
    drawArm(canvas, arm, shapes[i]);
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : planarTips(shapes[i])) points.push_back(toJson(p.point));
    out.push_back({{"points", points}});
  }
  canvas.save(o.svg);
  if (o.json) {
    printJson({{"svg", o.svg}, {"shapes", out}});
  } else {
    std::cout << "Wrote " << o.svg << ": the OctArm in three shapes\n";
  }
  return kSolved;
}
}  // namespace

namespace {
void addDemoCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand("demo", "Run the bundled demo and draw it as SVG");
  demo->add_option("--svg", o->svg, "Where to write the picture")->capture_default_str();
  demo->add_flag("--json", o->json, "Print JSON");
  bind(demo, result, [o]() { return runDemo(*o); });
}

const CommandRegistration registration(0, addDemoCommand);
}  // namespace

}  // namespace cgrasp::cli
