/// \file ReferenceCertification.h
/// The certified motion check as first written (conservative advancement, as in
/// CertifiedMotionValidator.h, without its caps, look-ahead or wrap argument): full margins
/// at every step, each step the margin over the remaining motion's displacement bound. It
/// is the reference the fast validator must agree with (tests/validity/test_motion.cpp)
/// and its baseline in bench_validity.
#pragma once

#include "cgrasp/validity/CertifiedMotionValidator.h"
#include "cgrasp/validity/CollisionChecker.h"

namespace cgrasp {

/// Certifies a -> b (a assumed valid) with `checker`'s full margins at every step.
MotionCertificate referenceCertify(const CollisionChecker& checker, const Configuration& a,
                                   const Configuration& b,
                                   const CertifiedMotionOptions& options = {});

}  // namespace cgrasp
