#include <iostream>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

namespace cgrasp::cli {

namespace {
struct FkOptions {
  std::string arm = "octarm";
  std::vector<double> kappa, length, phi;
  int samples = 0;
  bool json = false;
  bool ignore_limits = false;
};

int runFk(const FkOptions& o) {
  const Arm arm = loadArm(o.arm);
  const Configuration q = configurationFromOptions(arm, o.kappa, o.length, o.phi, o.ignore_limits);
  nlohmann::json out;
  if (!o.phi.empty() && q.phi.cwiseAbs().maxCoeff() > 0.0) {
    // A twisted arm leaves the table plane: report 3-D points (x, y, z).
    nlohmann::json points = nlohmann::json::array();
    for (int i = 0; i < q.sections(); ++i) {
      const int n = std::max(1, o.samples);
      if (i == 0) points.push_back({0.0, 0.0, 0.0});
      for (int k = 1; k <= n; ++k) {
        const Eigen::Vector3d p = spatialPointOnSection(q, i, q.length[i] * k / n);
        points.push_back({p.x(), p.y(), p.z()});
      }
    }
    out["points"] = points;
  } else {
    const std::vector<PlanarPose> poses =
        o.samples > 0 ? planarBackbone(q, o.samples) : planarTips(q);
    nlohmann::json points = nlohmann::json::array(), headings = nlohmann::json::array();
    for (const PlanarPose& p : poses) {
      points.push_back(toJson(p.point));
      headings.push_back(p.heading);
    }
    out["points"] = points;
    out["headings"] = headings;
  }
  if (o.json) {
    printJson(out);
  } else {
    std::cout << "arm " << arm.name() << ": " << out["points"].size() << " points\n";
    for (const auto& p : out["points"]) std::cout << "  " << p.dump() << '\n';
  }
  return kSolved;
}
}  // namespace

namespace {
void addFkCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<FkOptions>();
  CLI::App* fk = app.add_subcommand("fk", "Forward kinematics: base and section tip points");
  fk->add_option("--arm", o->arm, "Built-in arm name or arm file")->capture_default_str();
  fk->add_option("--kappa", o->kappa, "Section curvatures, 1/m, base first")->required();
  fk->add_option("--length", o->length, "Section lengths, m, base first")->required();
  fk->add_option("--phi", o->phi, "Section twists, rad (spatial arms)");
  fk->add_option("--samples", o->samples, "Points along each section instead of tips only")
      ->check(rangeOf(1, 100000));
  fk->add_flag("--ignore-limits", o->ignore_limits, "Evaluate outside the arm's ranges");
  fk->add_flag("--json", o->json, "Print JSON");
  bind(fk, result, [o]() { return runFk(*o); });
}

const CommandRegistration registration(10, addFkCommand);
}  // namespace

}  // namespace cgrasp::cli
