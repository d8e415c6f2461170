// Force closure predicted against lifted in physics (issue 11): a suite of grasps over
// circles, boxes and irregular polygons, wraps from 0.3 to 1.3, squeezes of 0 to 1.5 cm
// and frictions from 0 to 1. Each grasp is a free grasping configuration of the target's
// planning problem, reached from its pre-grasp (the distal section curled in a quarter,
// shortest), simulated with simulate's defaults. Prints one line per grasp (CSV) and
// the table of docs/BENCHMARKS.md.
//
//   bench_grasp_agreement [--count N] [--seed S] [--csv FILE]
#include <ompl/util/Console.h>

#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/physics/GraspSimulation.h"
#include "cgrasp/planners/GraspProblem.h"

using namespace cgrasp;

namespace {

constexpr double kPi = 3.14159265358979323846;

SceneObject randomTarget(std::mt19937_64& rng, int kind) {
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const Eigen::Vector2d centre(u(-0.35, 0.25), u(0.35, 0.8));
  SceneObject o;
  if (kind == 0) {
    o = SceneObject::makeCircle("target", centre, u(0.10, 0.16));
  } else if (kind == 1) {
    o = SceneObject::makeBox("target", centre, {u(0.14, 0.30), u(0.10, 0.26)}, u(0.0, kPi));
  } else {
    // Star-shaped about its centre, so simple; irregular radii and angles.
    const int n = std::uniform_int_distribution<int>(5, 8)(rng);
    const double r = u(0.12, 0.19);
    std::vector<double> angles;
    for (int k = 0; k < n; ++k) angles.push_back(2.0 * kPi * (k + u(-0.3, 0.3)) / n);
    std::vector<Eigen::Vector2d> v;
    for (double a : angles) v.push_back(centre + r * u(0.65, 1.0) * Eigen::Vector2d(std::cos(a), std::sin(a)));
    o = SceneObject::makePolygon("target", v);
  }
  o.height = u(0.08, 0.15);
  o.mass = u(0.2, 0.6);
  o.friction = u(0.0, 1.0) < 0.15 ? 0.0 : u(0.3, 1.0);
  return o;
}

struct Row {
  std::string kind;
  double wrap, squeeze, friction, mass;
  int grasp_case;
  GraspQuality quality;
  SimulationResult sim;
};

const char* kKinds[] = {"circle", "box", "polygon"};

}  // namespace

int main(int argc, char** argv) {
  int count = 120;
  std::uint64_t seed = 11;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count")) count = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Arm arm = loadArm("octarm");
  std::mt19937_64 rng(seed);
  std::vector<Row> rows;
  const double wraps[] = {0.3, 0.5, 0.7, 0.9, 1.1, 1.3};
  const double squeezes[] = {0.0, 0.005, 0.01, 0.015};
  int attempts = 0;
  while (static_cast<int>(rows.size()) < count && attempts < 100 * count) {
    ++attempts;
    const int kind = static_cast<int>(rows.size() % 3);
    Scene scene(arm);
    scene.objects.push_back(randomTarget(rng, kind));
    scene.target = "target";
    scene.wrap = wraps[std::uniform_int_distribution<int>(0, 5)(rng)];
    scene.squeeze = squeezes[std::uniform_int_distribution<int>(0, 3)(rng)];
    GraspProblemOptions options;
    options.goal.prefer_force_closure = false;  // every free grasp, closure or not
    GraspProblem problem(scene, options);
    if (!problem.goal() || problem.goal()->entries().empty()) continue;
    const auto& entries = problem.goal()->entries();
    const GraspConfiguration& chosen =
        entries[std::uniform_int_distribution<size_t>(0, entries.size() - 1)(rng)].grasp;
    const Configuration grasp = chosen.q;
    Configuration pre = grasp;
    const int d = arm.sectionCount() - 1;
    pre.kappa[d] *= 0.25;
    pre.length[d] = arm.section(d).length.min;
    bool clear = true;
    for (int k = 0; k <= 100 && clear; ++k) {
      clear = problem.checker()->isValid(interpolate(pre, grasp, k / 100.0));
    }
    if (!clear) continue;
    scene.start = pre;
    Row row{kKinds[kind], scene.wrap, scene.squeeze, scene.objects[0].friction,
            scene.objects[0].mass, chosen.grasp_case, {}, {}};
    row.quality = evaluateGrasp(arm, grasp, scene.objects[0], scene.squeeze);
    row.sim = simulateGrasp(scene, {pre, grasp});
    rows.push_back(row);
    std::cerr << rows.size() << "/" << count << '\r';
  }
  std::ofstream out;
  if (!csv.empty()) out.open(csv);
  std::ostream& table = csv.empty() ? std::cout : out;
  table << "kind,case,wrap,squeeze,friction,mass,force_closure,quality,enclosure,contact_arc_deg,"
           "reached,lifted,rise,slip,tilt_deg,push,max_grip\n";
  int agree = 0, tp = 0, tn = 0, fp = 0, fn = 0;
  for (const Row& r : rows) {
    const bool predicted = r.quality.force_closure, lifted = r.sim.lifted;
    agree += predicted == lifted;
    tp += predicted && lifted;
    tn += !predicted && !lifted;
    fp += predicted && !lifted;
    fn += !predicted && lifted;
    table << r.kind << ',' << r.grasp_case << ',' << r.wrap << ',' << r.squeeze << ','
          << r.friction << ',' << r.mass << ',' << predicted << ',' << r.quality.quality << ','
          << r.quality.enclosure << ',' << r.quality.contact_arc * 180 / kPi << ','
          << r.sim.execution.reached() << ',' << lifted << ',' << r.sim.rise << ','
          << r.sim.slip << ',' << r.sim.tilt * 180 / kPi << ',' << r.sim.target_push << ','
          << r.sim.max_grip_force << '\n';
  }
  std::cout << "\n| | lifted | not lifted |\n|---|---|---|\n"
            << "| force closure predicted | " << tp << " | " << fp << " |\n"
            << "| not force closure | " << fn << " | " << tn << " |\n\n"
            << "agreement " << agree << " / " << rows.size() << " = " << std::fixed
            << std::setprecision(1) << 100.0 * agree / std::max<size_t>(rows.size(), 1)
            << " % (seed " << seed << ", " << attempts << " scenes drawn)\n";
  return 0;
}
