#include "cgrasp/kinematics/PlanarKinematics.h"

#include <algorithm>
#include <stdexcept>

namespace cgrasp {

void planarTips(const Configuration& q, PlanarPose* tips) {
  tips[0] = PlanarPose{};
  for (int i = 0; i < q.sections(); ++i) tips[i + 1] = advance(tips[i], q.kappa[i], q.length[i]);
}

std::vector<PlanarPose> planarTips(const Configuration& q) {
  std::vector<PlanarPose> tips(static_cast<size_t>(q.sections()) + 1);
  planarTips(q, tips.data());
  return tips;
}

std::vector<PlanarPose> planarBackbone(const Configuration& q, int samples_per_section) {
  if (samples_per_section < 1) throw std::invalid_argument("samples_per_section must be >= 1");
  std::vector<PlanarPose> out;
  out.reserve(1 + static_cast<size_t>(samples_per_section * q.sections()));
  PlanarPose base;
  out.push_back(base);
  for (int i = 0; i < q.sections(); ++i) {
    for (int k = 1; k <= samples_per_section; ++k) {
      out.push_back(advance(base, q.kappa[i], q.length[i] * k / samples_per_section));
    }
    base = out.back();
  }
  return out;
}

std::vector<PlanarPose> planarBackboneAtSpacing(const Configuration& q, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("spacing must be positive");
  std::vector<PlanarPose> out{PlanarPose{}};
  PlanarPose base;
  for (int i = 0; i < q.sections(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil(q.length[i] / spacing)));
    for (int k = 1; k <= n; ++k) out.push_back(advance(base, q.kappa[i], q.length[i] * k / n));
    base = out.back();
  }
  return out;
}

PlanarPose planarPointOnSection(const Configuration& q, int section, double u) {
  PlanarPose base;
  for (int i = 0; i < section; ++i) base = advance(base, q.kappa[i], q.length[i]);
  return advance(base, q.kappa[section], std::clamp(u, 0.0, q.length[section]));
}

}  // namespace cgrasp
