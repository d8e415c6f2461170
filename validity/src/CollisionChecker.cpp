#include "cgrasp/validity/CollisionChecker.h"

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

bool CollisionChecker::isValid(const Configuration& q) const {
  return withinLimits(q) && !collides(q);
}

}  // namespace cgrasp
