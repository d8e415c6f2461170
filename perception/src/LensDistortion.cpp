#include "cgrasp/perception/LensDistortion.h"

#include <Eigen/LU>
#include <cmath>

namespace cgrasp::perception {

Eigen::Vector2d PlumbBob::distort(const Eigen::Vector2d& p) const {
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d PlumbBob::undistort(const Eigen::Vector2d& q) const {
  if (isZero()) return q;
  // Fixed point p = (q - tangential(p)) / radial(p) gets close quickly; Newton on
  // distort(p) = q with a finite-difference Jacobian then makes it exact.
  Eigen::Vector2d p = q;
  for (int i = 0; i < 20; ++i) {
    const double r2 = p.squaredNorm();
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const Eigen::Vector2d tangential(2.0 * p1 * p.x() * p.y() + p2 * (r2 + 2.0 * p.x() * p.x()),
                                     p1 * (r2 + 2.0 * p.y() * p.y()) + 2.0 * p2 * p.x() * p.y());
    p = (q - tangential) / radial;
  }
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2d residual = distort(p) - q;
    if (residual.norm() < 1e-14) break;
    const double h = 1e-7;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) =
        (distort(p + Eigen::Vector2d(h, 0.0)) - distort(p - Eigen::Vector2d(h, 0.0))) / (2 * h);
    jacobian.col(1) =
        (distort(p + Eigen::Vector2d(0.0, h)) - distort(p - Eigen::Vector2d(0.0, h))) / (2 * h);
    if (!(std::abs(jacobian.determinant()) > 1e-12)) break;
    p -= jacobian.inverse() * residual;
  }
  return p;
}

}  // namespace cgrasp::perception
