/// \file Sinc.h
/// Smooth forms that keep constant-curvature kinematics exact at kappa = 0.
#pragma once

#include <cmath>

namespace cgrasp {

/// sin(x)/x, continuous through x = 0 (a Taylor series where sin(x)/x loses digits).
inline double sinc(double x) {
  // Below 1e-3 the series truncation error is under x^8/9! ~ 1e-30: exact in double.
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
  }
  return std::sin(x) / x;
}

/// (1 - cos x)/x, continuous through x = 0; written through sinc so it never divides by x.
inline double cosc(double x) {
  const double s = sinc(0.5 * x);
  return 0.5 * x * s * s;
}

}  // namespace cgrasp
