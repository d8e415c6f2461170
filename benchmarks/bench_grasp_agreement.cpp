// Force closure predicted against lifted in physics (issue 11): a suite of grasps over
// circles (by the OctArm with uniform 25 mm tubes, below), boxes and irregular polygons, wraps from
// 0.3 to 1.3, squeezes of 0 to 1.5 cm and frictions from 0 to 1. Each grasp is a free grasping
// configuration of the target's planning problem, reached from its pre-grasp (the distal section
// curled in a quarter, shortest), simulated with simulate's defaults. Prints one line per grasp
// (CSV) and the table of docs/BENCHMARKS.md.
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
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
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
    for (double a : angles)
      v.push_back(centre + r * u(0.65, 1.0) * Eigen::Vector2d(std::cos(a), std::sin(a)));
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
  GraspQuality closed;  // the contacts that press once the wrap closes by simulate's grip
  SimulationResult sim;
};

const char* kKinds[] = {"circle", "box", "polygon"};

/// The grip force when the lift began (N), 0 when it never did.
double gripAtLift(const SimulationResult& r) {
  for (const auto& shot : r.snapshots) {
    if (shot.label != "lift begins") continue;
    for (const auto& s : r.samples) {
      if (s.time >= shot.time) return s.grip_force;
    }
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 120;
  std::uint64_t seed = 11;
  std::string csv, dump;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count")) count = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
    if (!std::strcmp(argv[i], "--dump")) dump = argv[i + 1];
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Arm octarm = loadArm("octarm");
  // The OctArm's tubes taper (45, 35, 25 mm): section 2, tangent to the object circle that
  // section 3's tube fits, would cut 10 mm into any cylinder, so no circle has a free
  // grasp. Circles are wrapped by the same arm with every tube 25 mm.
  std::vector<SectionSpec> uniform = octarm.sections();
  for (auto& section : uniform) section.radius = uniform.back().radius;
  const Arm uniform_arm("octarm-uniform-tube", uniform);
  std::mt19937_64 rng(seed);
  std::vector<Row> rows;
  const double wraps[] = {0.3, 0.5, 0.7, 0.9, 1.1, 1.3};
  const double squeezes[] = {0.0, 0.005, 0.01, 0.015};
  int attempts = 0, with_goal = 0;
  while (static_cast<int>(rows.size()) < count && attempts < 100 * count) {
    ++attempts;
    const int kind = static_cast<int>(rows.size() % 3);
    const Arm& arm = kind == 0 ? uniform_arm : octarm;
    Scene scene(arm);
    scene.objects.push_back(randomTarget(rng, kind));
    scene.target = "target";
    scene.wrap = wraps[std::uniform_int_distribution<int>(0, 5)(rng)];
    scene.squeeze = squeezes[std::uniform_int_distribution<int>(0, 3)(rng)];
    GraspProblemOptions options;
    options.goal.prefer_force_closure = false;  // every free grasp, closure or not
    GraspProblem problem(scene, options);
    if (std::getenv("CGRASP_AGREEMENT_DEBUG")) std::cerr << problem.reason() << "\n";
    if (!problem.goal() || problem.goal()->entries().empty()) continue;
    ++with_goal;
    const auto& entries = problem.goal()->entries();
    const GraspConfiguration& chosen =
        entries[std::uniform_int_distribution<size_t>(0, entries.size() - 1)(rng)].grasp;
    const Configuration grasp = chosen.q;
    // The first pre-grasp (distal section less curled, shorter) from which the wrap
    // closes clear of everything: straightening it too far can cross section 1.
    const int d = arm.sectionCount() - 1;
    Configuration pre = grasp;
    bool clear = false;
    for (double curl : {0.25, 0.5, 0.7, 0.85}) {
      for (double retract : {1.0, 0.5, 0.0}) {
        pre = grasp;
        pre.kappa[d] *= curl;
        pre.length[d] += retract * (arm.section(d).length.min - grasp.length[d]);
        clear = true;
        for (int k = 0; k <= 100 && clear; ++k) {
          clear = problem.checker()->isValid(interpolate(pre, grasp, k / 100.0));
        }
        if (clear) break;
      }
      if (clear) break;
    }
    if (!clear) continue;
    scene.start = pre;
    Row row{kKinds[kind],
            scene.wrap,
            scene.squeeze,
            scene.objects[0].friction,
            scene.objects[0].mass,
            chosen.grasp_case,
            {},
            {},
            {}};
    row.quality = evaluateGrasp(arm, grasp, scene.objects[0], scene.squeeze);
    {
      const ObjectFrame frame = objectFrame(scene.objects[0]);
      std::vector<GraspContact> pressing;
      for (const auto& c : graspContacts(arm, closedGrip(arm, grasp, SimulationOptions{}.grip),
                                         scene.objects[0], frame)) {
        if (c.depth > 0.0) pressing.push_back(c);
      }
      row.closed = evaluateContacts(pressing, scene.objects[0].friction, frame);
    }
    row.sim = simulateGrasp(scene, {pre, grasp});
    if (!dump.empty()) {
      // Each grasp as a scene and a path that `cgrasp simulate --no-verify` replays.
      const std::string stem = dump + "/grasp_" + std::to_string(rows.size());
      std::vector<SectionSpec> sections = arm.sections();
      writeSceneFile(stem + ".yaml", scene, kind == 0 ? stem + "_arm.yaml" : "octarm");
      if (kind == 0) {
        std::ofstream a(stem + "_arm.yaml");
        a << "name: octarm-uniform-tube\nsections:\n";
        for (const auto& sec : sections) {
          a << "  - {kappa: [" << sec.kappa.min << ", " << sec.kappa.max << "], length: ["
            << sec.length.min << ", " << sec.length.max << "], radius: " << sec.radius
            << ", kappa_rate: " << sec.kappa_rate << ", length_rate: " << sec.length_rate
            << ", bending_stiffness: " << sec.bending_stiffness << ", mass: " << sec.mass << "}\n";
        }
      }
      std::ofstream p(stem + ".json");
      p << std::setprecision(17) << "[";
      for (const Configuration* q : {static_cast<const Configuration*>(&pre), &grasp}) {
        p << (q == &pre ? "" : ", ") << "{\"kappa\": [" << q->kappa[0] << ", " << q->kappa[1]
          << ", " << q->kappa[2] << "], \"length\": [" << q->length[0] << ", " << q->length[1]
          << ", " << q->length[2] << "]}";
      }
      p << "]\n";
    }
    rows.push_back(row);
    std::cerr << rows.size() << "/" << count << '\r';
  }
  std::ofstream out;
  if (!csv.empty()) out.open(csv);
  std::ostream& table = csv.empty() ? std::cout : out;
  table
      << "kind,case,wrap,squeeze,friction,mass,force_closure,quality,enclosure,contact_arc_deg,"
         "epsilon,closed_fc,closed_epsilon,closed_enclosure,reached,lifted,rise,slip,tilt_deg,push,"
         "max_grip,grip_at_lift\n";
  int agree = 0, tp = 0, tn = 0, fp = 0, fn = 0;
  for (const Row& r : rows) {
    const bool predicted = r.quality.force_closure, lifted = r.sim.lifted;
    agree += predicted == lifted;
    tp += predicted && lifted;
    tn += !predicted && !lifted;
    fp += predicted && !lifted;
    fn += !predicted && lifted;
    table << r.kind << ',' << r.grasp_case << ',' << r.wrap << ',' << r.squeeze << ',' << r.friction
          << ',' << r.mass << ',' << predicted << ',' << r.quality.quality << ','
          << r.quality.enclosure << ',' << r.quality.contact_arc * 180 / kPi << ','
          << r.quality.epsilon << ',' << r.closed.force_closure << ',' << r.closed.epsilon << ','
          << r.closed.enclosure << ',' << r.sim.execution.reached() << ',' << lifted << ','
          << r.sim.rise << ',' << r.sim.slip << ',' << r.sim.tilt * 180 / kPi << ','
          << r.sim.target_push << ',' << r.sim.max_grip_force << ',' << gripAtLift(r.sim) << '\n';
  }
  std::cout << "\n| | lifted | not lifted |\n|---|---|---|\n"
            << "| force closure predicted | " << tp << " | " << fp << " |\n"
            << "| not force closure | " << fn << " | " << tn << " |\n\n"
            << "agreement " << agree << " / " << rows.size() << " = " << std::fixed
            << std::setprecision(1) << 100.0 * agree / std::max<size_t>(rows.size(), 1)
            << " % (seed " << seed << ", " << attempts << " scenes drawn, " << with_goal
            << " with a free grasp)\n";
  return 0;
}
