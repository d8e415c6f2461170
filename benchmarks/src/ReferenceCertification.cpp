#include "cgrasp/benchmarks/ReferenceCertification.h"

#include <algorithm>

#include "cgrasp/kinematics/MotionBounds.h"

namespace cgrasp {

MotionCertificate referenceCertify(const CollisionChecker& checker, const Configuration& a,
                                   const Configuration& b, const CertifiedMotionOptions& o) {
  MotionCertificate cert;
  cert.checks = 1;
  if (!checker.isValid(b) || !checker.withinLimits(a)) return cert;
  if (!(displacementBound(a, b) > 0.0)) {
    cert.valid = true;
    cert.last_valid = 1.0;
    return cert;
  }
  const double f = o.target_forgiveness;
  for (double t = 0.0; cert.checks < o.max_checks;) {
    const Configuration q = interpolate(a, b, t);
    const Margins m = checker.margins(q);
    ++cert.checks;
    if (m.objects >= -kContactTolerance && m.target >= -kContactTolerance &&
        m.self >= -kContactTolerance) {
      cert.last_valid = t;
    }
    const double c = std::min({m.objects, m.target + f, 0.5 * m.self});
    if (!(c >= o.min_margin)) return cert;
    const double rest = displacementBound(q, b);
    if (!(rest > 0.0) || c >= rest) break;
    t += (1.0 - t) * c / rest;
    if (t >= 1.0) break;
  }
  if (cert.checks >= o.max_checks) return cert;
  cert.valid = true;
  cert.last_valid = 1.0;
  return cert;
}

}  // namespace cgrasp
