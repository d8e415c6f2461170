/// \file Sinc.h
/// Smooth forms that keep constant-curvature kinematics exact at kappa = 0: the one home
/// of the sinc series.
#pragma once

#include <cmath>

namespace cgrasp {

/// sin(x)/x from a sin x the caller already has (one sincos serves several forms),
/// continuous through x = 0: a Taylor series where sin(x)/x loses digits.
inline double sincFrom(double x, double sin_x) {
  // Below 1e-3 the series truncation error is under x^8/9! ~ 1e-30: exact in double.
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
  }
  return sin_x / x;
}

/// sin(x)/x, continuous through x = 0.
inline double sinc(double x) {
  return sincFrom(x, std::abs(x) < 1e-3 ? 0.0 : std::sin(x));
}

/// (1 - cos x)/x from known sin x and cos x, exact near 0: sin^2 x / (x (1 + cos x)) has
/// no cancellation for small x, (1 - cos x)/x none for large.
inline double coscFrom(double x, double sin_x, double cos_x) {
  if (std::abs(x) < 1.0) return sin_x * sincFrom(x, sin_x) / (1.0 + cos_x);
  return (1.0 - cos_x) / x;
}

/// (1 - cos x)/x, continuous through x = 0; written through sinc so it never divides by x.
inline double cosc(double x) {
  const double s = sinc(0.5 * x);
  return 0.5 * x * s * s;
}

}  // namespace cgrasp
