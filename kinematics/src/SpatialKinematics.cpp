#include "cgrasp/kinematics/SpatialKinematics.h"

#include <algorithm>

#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp {

Eigen::Isometry3d sectionTransform(double kappa, double s, double phi) {
  // Twist about the base tangent, then bend by theta = kappa s in the local x-z plane.
  // The bent tip sits at s (-cosc(theta), 0, sinc(theta)) and the tangent turns from +z
  // towards -x, i.e. a rotation by -theta about +y.
  const double theta = kappa * s;
  Eigen::Isometry3d bend = Eigen::Isometry3d::Identity();
  bend.linear() = Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  bend.translation() = s * Eigen::Vector3d(-cosc(theta), 0.0, sinc(theta));
  const Eigen::Isometry3d twist(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()));
  return twist * bend;
}

std::vector<Eigen::Isometry3d> spatialTips(const Configuration& q) {
  std::vector<Eigen::Isometry3d> tips{Eigen::Isometry3d::Identity()};
  for (int i = 0; i < q.sections(); ++i) {
    tips.push_back(tips.back() * sectionTransform(q.kappa[i], q.length[i], q.phi[i]));
  }
  return tips;
}

Eigen::Vector3d spatialPointOnSection(const Configuration& q, int section, double u) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  for (int i = 0; i < section; ++i)
    base = base * sectionTransform(q.kappa[i], q.length[i], q.phi[i]);
  const double uu = std::clamp(u, 0.0, q.length[section]);
  return (base * sectionTransform(q.kappa[section], uu, q.phi[section])).translation();
}

}  // namespace cgrasp
