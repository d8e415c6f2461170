#include "cgrasp/planners/SceneGenerator.h"

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/planners/GraspPlanning.h"
#include "cgrasp/planners/GraspProblem.h"
#include "cgrasp/validity/CertifiedMotionValidator.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/StateValidity.h"

namespace cgrasp {

namespace ob = ompl::base;

namespace {
using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Configuration randomConfiguration(const Arm& arm, Rng& rng) {
  Configuration q(arm.sectionCount());
  for (int i = 0; i < arm.sectionCount(); ++i) {
    q.kappa[i] = uniform(rng, arm.section(i).kappa.min, arm.section(i).kappa.max);
    q.length[i] = uniform(rng, arm.section(i).length.min, arm.section(i).length.max);
  }
  return q;
}

// A star-shaped polygon of 5-7 vertices with radii in [0.75, 1] x radius, so its
// minimum enclosing circle is close to `radius`.
SceneObject randomTarget(Rng& rng, const Eigen::Vector2d& centre, double radius) {
  const int n = 5 + static_cast<int>(rng() % 3);
  std::vector<Eigen::Vector2d> vertices;
  const double phase = uniform(rng, 0.0, 2.0 * M_PI);
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2.0 * M_PI * (k + uniform(rng, -0.25, 0.25)) / n;
    const double r = radius * uniform(rng, 0.75, 1.0);
    vertices.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return SceneObject::makePolygon("target", vertices);
}

SceneObject randomObstacle(Rng& rng, const std::string& id, const Eigen::Vector2d& centre,
                           const SceneGeneratorOptions& o) {
  const double size = uniform(rng, o.min_obstacle_size, o.max_obstacle_size);
  switch (rng() % 3) {
    case 0:
      return SceneObject::makeCircle(id, centre, size);
    case 1:
      return SceneObject::makeBox(id, centre, {2.0 * size, 2.0 * size * uniform(rng, 0.4, 1.0)},
                                  uniform(rng, -M_PI, M_PI));
    default: {
      std::vector<Eigen::Vector2d> v;
      const int n = 3 + static_cast<int>(rng() % 3);
      const double phase = uniform(rng, 0.0, 2.0 * M_PI);
      for (int k = 0; k < n; ++k) {
        const double a = phase + 2.0 * M_PI * k / n;
        v.push_back(centre + size * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      return SceneObject::makePolygon(id, v);
    }
  }
}

// True when every segment of `path` is certified valid in `scene` (the exact checker and
// the certified motion validator, as the planners use them).
bool pathValid(const Scene& scene, const std::vector<Configuration>& path) {
  auto checker = std::make_shared<ExactPlanarChecker>(scene);
  if (!checker->isValid(path.front())) return false;
  auto space = std::make_shared<ContinuumStateSpace>(scene.arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(si, checker));
  const CertifiedMotionValidator validator(si, checker);
  for (size_t i = 1; i < path.size(); ++i) {
    if (!validator.certify(path[i - 1], path[i]).valid) return false;
  }
  return true;
}

bool generateOne(const Arm& arm, const SceneGeneratorOptions& o, Rng& rng, GeneratedScene* out) {
  // Target where the arm has free grasps from a valid start.
  Scene scene(arm);
  scene.wrap = o.wrap;
  scene.target = "target";
  scene.source = "generated";
  const double reach = arm.maxTotalLength();
  const Eigen::Vector2d centre(uniform(rng, -0.6 * reach, 0.6 * reach),
                               uniform(rng, 0.1 * reach, 0.8 * reach));
  scene.objects = {
      randomTarget(rng, centre, uniform(rng, o.min_target_radius, o.max_target_radius))};
  scene.start = randomConfiguration(arm, rng);
  GraspProblemOptions options;
  options.goal.count = 16;
  options.goal.seed = rng();
  GraspProblem empty(scene, options);
  if (!empty.feasible()) return false;

  // Witness: straight to a free grasp, or through one via configuration.
  const auto& entries = empty.goal()->entries();
  const Configuration goal = entries[rng() % entries.size()].grasp.q;
  std::vector<Configuration> witness{scene.start, goal};
  if (!pathValid(scene, witness)) {
    bool found = false;
    for (int attempt = 0; attempt < 50 && !found; ++attempt) {
      const Configuration via = randomConfiguration(arm, rng);
      witness = {scene.start, via, goal};
      found = pathValid(scene, witness);
    }
    if (!found) return false;
  }

  // Obstacles that leave the witness valid; half of them on the straight motion's sweep.
  const int wanted =
      o.min_obstacles +
      static_cast<int>(rng() % static_cast<unsigned>(o.max_obstacles - o.min_obstacles + 1));
  int placed = 0;
  for (int attempt = 0; attempt < 400 && placed < wanted; ++attempt) {
    Eigen::Vector2d at;
    if (attempt % 2 == 0) {
      const Configuration q = interpolate(scene.start, goal, uniform(rng, 0.1, 0.9));
      const int section = static_cast<int>(rng() % static_cast<unsigned>(arm.sectionCount()));
      at = planarPointOnSection(q, section, uniform(rng, 0.0, 1.0) * q.length[section]).point;
    } else {
      at = {uniform(rng, -reach, reach), uniform(rng, 0.0, reach)};
    }
    Scene trial = scene;
    trial.objects.push_back(randomObstacle(rng, "obstacle" + std::to_string(placed + 1), at, o));
    // Keep obstacles off the target: overlapping outlines make the grasp ill-defined.
    const auto tb = scene.objects.front().bounds();
    const auto ob_box = trial.objects.back().bounds();
    const bool overlaps = (ob_box.first.array() < tb.second.array() + 0.02).all() &&
                          (ob_box.second.array() > tb.first.array() - 0.02).all();
    if (overlaps || !pathValid(trial, witness)) continue;
    scene = trial;
    ++placed;
  }
  if (placed < o.min_obstacles) return false;
  out->scene = scene;
  out->witness = witness;
  return true;
}
}  // namespace

std::vector<GeneratedScene> generateScenes(const Arm& arm, int count,
                                           const SceneGeneratorOptions& o) {
  if (count < 0) throw InputError("scene generator: count must not be negative");
  if (o.min_obstacles < 0 || o.max_obstacles < o.min_obstacles) {
    throw InputError("scene generator: obstacles must be a range min-max with 0 <= min <= max");
  }
  if (!(o.wrap > 0.0 && o.wrap <= 2.0)) throw InputError("scene generator: wrap must be in (0, 2]");
  std::vector<GeneratedScene> scenes;
  for (int k = 0; k < count; ++k) {
    Rng rng(o.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(k));
    GeneratedScene g{Scene(arm), {}};
    int tries = 0;
    while (!generateOne(arm, o, rng, &g)) {
      if (++tries > 2000)
        throw InputError("scene generator: no feasible scene found for these options");
    }
    g.scene.source =
        "generated scene " + std::to_string(k) + " (seed " + std::to_string(o.seed) + ")";
    scenes.push_back(std::move(g));
  }
  return scenes;
}

}  // namespace cgrasp
