// The family of case 5 or 6: sections 2 and 3 both on the object circle after section 1
// from the base (BaseArc), free (s2, s3) with s2 + s3 in [a pi r, 2 pi r].
#include <algorithm>

#include "GraspCaseSupport.h"

namespace cgrasp::detail {

namespace {

class OnCircleFamily : public GraspFamily {
 public:
  OnCircleFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& base, double r,
                 const GraspOptions& options, const Range& s2, const Range& s3)
      : GraspFamily(grasp_case),
        arm_(std::move(arm)),
        base_(base),
        r_(r),
        options_(options),
        s2_(s2),
        s3_(s3) {
    ParameterCell cell;
    cell.lo = {s2.min, s3.min, 0.0};
    cell.hi = {s2.max, s3.max, 0.0};
    cell.weight = std::max(s2.width(), 1e-300) * std::max(s3.width(), 1e-300);
    setCells({cell});
  }
  int dimension() const override { return 2; }
  std::vector<const char*> parameterNames() const override { return {"s2", "s3"}; }
  bool evaluate(int, const double* p, GraspConfiguration* out) const override {
    const double total = p[0] + p[1];
    if (total < options_.wrap * kPi * r_ - options_.tolerance ||
        total > 2.0 * kPi * r_ + options_.tolerance)
      return false;
    const double k = -base_.sigma / r_;
    out->grasp_case = graspCase();
    out->q = Configuration({base_.k1, k, k}, {base_.s1, p[0], p[1]});
    out->pair = -1;
    if (!arm_->admits(out->q, options_.tolerance)) return false;
    fillGeometry(out, 1);
    return true;
  }
  GraspConfiguration representative() const override {
    // Middle of the feasible s2, then the middle of the s3 that completes the wrap.
    const double lo = options_.wrap * kPi * r_, hi = 2.0 * kPi * r_;
    const double s2 = 0.5 * (std::max(s2_.min, lo - s3_.max) + std::min(s2_.max, hi - s3_.min));
    const double s3 = 0.5 * (std::max(s3_.min, lo - s2) + std::min(s3_.max, hi - s2));
    const double p[2] = {s2, s3};
    return feasibleAt(*this, 0, p, "grasp family: representative infeasible");
  }

 private:
  std::shared_ptr<const Arm> arm_;
  BaseArc base_;
  double r_;
  GraspOptions options_;
  Range s2_, s3_;
};

}  // namespace

GraspFamilyPtr makeOnCircleFamily(int grasp_case, std::shared_ptr<const Arm> arm,
                                  const BaseArc& base, double r, const GraspOptions& options,
                                  const Range& s2, const Range& s3) {
  return std::make_shared<OnCircleFamily>(grasp_case, std::move(arm), base, r, options, s2, s3);
}

}  // namespace cgrasp::detail
