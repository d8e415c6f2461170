#include "cgrasp/validity/ArcCapsules.h"

#include <algorithm>
#include <cmath>

#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp {

int capsuleCount(double kappa, double s, double excess) {
  const double y = std::min(1.0, std::sqrt(excess * std::abs(kappa) / 4.0));
  // y / asin(y) -> 1 as y -> 0; the series keeps it exact there.
  const double ratio = y < 1e-4 ? 1.0 - y * y / 6.0 : y / std::asin(y);
  const double n = std::ceil(y * s / excess * ratio);
  return std::clamp(static_cast<int>(n), 1, kMaxCapsulesPerSection);
}

int coverSection(const PlanarPose& base, double kappa, double s, double excess, ChordCapsule* out) {
  const int n = capsuleCount(kappa, s, excess);
  const double ds = s / n;
  const double half = 0.5 * kappa * ds;
  const double chord = ds * sinc(half);
  const double sagitta = 0.5 * ds * std::abs(cosc(half));
  // Successive chords turn by kappa ds; rotate the mid-chord direction instead of calling
  // trigonometric functions per capsule.
  const double c1 = std::cos(2.0 * half), s1 = std::sin(2.0 * half);
  Eigen::Vector2d dir = tangentAt(base.heading + half);
  Eigen::Vector2d p = base.point;
  for (int k = 0; k < n; ++k) {
    out[k].a = p;
    p += chord * dir;
    out[k].b = p;
    out[k].sagitta = sagitta;
    // t(psi) = (-sin psi, cos psi): adding d to psi is the plane rotation of t by d.
    dir = Eigen::Vector2d(c1 * dir.x() - s1 * dir.y(), s1 * dir.x() + c1 * dir.y());
  }
  return n;
}

}  // namespace cgrasp
