#include "cgrasp/validity/CollisionChecker.h"

#include <cmath>
#include <limits>

namespace cgrasp {

std::vector<std::string> Evaluation::hitNames(const Scene& scene) const {
  std::vector<std::string> names;
  for (int k : hit_objects) names.push_back(scene.objects[static_cast<size_t>(k)].id);
  if (self) names.emplace_back("self");
  if (limits) names.emplace_back("limits");
  return names;
}

CollisionChecker::CollisionChecker(Scene scene)
    : scene_(std::move(scene)), sections_(scene_.arm.sectionCount()) {
  validateScene(scene_);
  const int target = scene_.targetIndex();
  for (size_t k = 0; k < scene_.objects.size(); ++k) {
    for (int i = 0; i < sections_; ++i) {
      const double r = scene_.arm.section(i).radius;
      required_.push_back(static_cast<int>(k) == target ? r - scene_.squeeze : r);
    }
  }
}

bool CollisionChecker::withinLimits(const Configuration& q) const {
  return q.sections() == sections_ && scene_.arm.admits(q, 1e-12);
}

bool CollisionChecker::geometryDefined(const Configuration& q) const {
  if (q.sections() != sections_) return false;
  const double reach = kGeometryReach * scene_.arm.maxTotalLength();
  for (int i = 0; i < q.sections(); ++i) {
    if (!(std::abs(q.kappa[i]) <= kGeometryCurvature) || !(q.length[i] >= 0.0) ||
        !(q.length[i] <= reach) || !std::isfinite(q.phi[i])) {
      return false;
    }
  }
  return true;
}

bool CollisionChecker::judgeWithoutGeometry(const Configuration& q, Evaluation* out) const {
  if (geometryDefined(q)) return false;
  out->hit_objects.clear();
  out->limits = true;
  out->self = false;
  out->clearance = -std::numeric_limits<double>::infinity();
  out->valid = false;
  return true;
}

bool CollisionChecker::isValid(const Configuration& q) const {
  return withinLimits(q) && !collides(q);
}

}  // namespace cgrasp
