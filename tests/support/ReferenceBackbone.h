/// \file ReferenceBackbone.h
/// Independent reference for the kinematics: the backbone ODE dpsi/ds = kappa,
/// dp/ds = (-sin psi, cos psi), integrated by classical Runge-Kutta in long double.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp::test {

struct ReferencePose {
  long double x = 0, z = 0, psi = 0;
};

/// Integrates section after section with `steps` RK4 steps per section.
inline ReferencePose integrateBackbone(const Configuration& q, int steps = 2000,
                                       int last_section = -1, long double last_length = -1) {
  ReferencePose p;
  const int n = last_section < 0 ? q.sections() : last_section + 1;
  for (int i = 0; i < n; ++i) {
    const long double kappa = q.kappa[i];
    const long double s = (i == last_section && last_length >= 0) ? last_length : q.length[i];
    const long double h = s / steps;
    for (int k = 0; k < steps; ++k) {
      // psi is linear in s, so the stages only need psi at s, s + h/2 and s + h.
      const long double psi0 = p.psi, psi_mid = p.psi + kappa * h / 2, psi1 = p.psi + kappa * h;
      p.x += h / 6 * (-std::sin(psi0) - 4 * std::sin(psi_mid) - std::sin(psi1));
      p.z += h / 6 * (std::cos(psi0) + 4 * std::cos(psi_mid) + std::cos(psi1));
      p.psi = psi1;
    }
  }
  return p;
}

}  // namespace cgrasp::test
