#include "cgrasp/kinematics/MotionBounds.h"

#include <cmath>

namespace cgrasp {

void sectionSensitivities(const SectionVector& max_abs_kappa, const SectionVector& max_length,
                          SectionSensitivity* out) {
  double downstream = 0.0;
  for (int i = static_cast<int>(max_length.size()) - 1; i >= 0; --i) {
    const double s = max_length[i];
    out[i].kappa = 0.5 * s * s + s * downstream;
    out[i].length = 1.0 + max_abs_kappa[i] * downstream;
    out[i].phi = s + downstream;
    downstream += s;
  }
}

std::vector<SectionSensitivity> globalSensitivities(const Arm& arm) {
  const int n = arm.sectionCount();
  SectionVector kappa(n), length(n);
  for (int i = 0; i < n; ++i) {
    kappa[i] = arm.section(i).kappa.maxAbs();
    length[i] = arm.section(i).length.max;
  }
  std::vector<SectionSensitivity> out(static_cast<size_t>(n));
  sectionSensitivities(kappa, length, out.data());
  return out;
}

double displacementBound(const Configuration& a, const Configuration& b) {
  const int n = a.sections();
  const SectionVector kappa = a.kappa.cwiseAbs().cwiseMax(b.kappa.cwiseAbs());
  const SectionVector length = a.length.cwiseMax(b.length);
  SectionSensitivity sens[kMaxSections];
  sectionSensitivities(kappa, length, sens);
  double bound = 0.0;
  for (int i = 0; i < n; ++i) {
    bound += std::abs(b.kappa[i] - a.kappa[i]) * sens[i].kappa +
             std::abs(b.length[i] - a.length[i]) * sens[i].length +
             std::abs(wrapAngle(b.phi[i] - a.phi[i])) * sens[i].phi;
  }
  return bound;
}

}  // namespace cgrasp
