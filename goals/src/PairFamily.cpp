// The family of one of cases 7-10 (two internally tangent object circles A and B):
// section 2 on A up to their tangent point v1, section 3 on B; free s3.
#include <algorithm>

#include "GraspCaseSupport.h"

namespace cgrasp::detail {

namespace {

class PairFamily : public GraspFamily {
 public:
  PairFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& base, double k2,
             double s2, double k3, const Range& s3, const GraspOptions& options, int pair)
      : GraspFamily(grasp_case),
        arm_(std::move(arm)),
        base_(base),
        k2_(k2),
        s2_(s2),
        k3_(k3),
        s3_(s3),
        options_(options),
        pair_(pair) {
    ParameterCell cell;
    cell.lo = {s3.min, 0.0, 0.0};
    cell.hi = {s3.max, 0.0, 0.0};
    cell.weight = std::max(s3.width(), 1e-300);
    setCells({cell});
  }
  int dimension() const override { return 1; }
  std::vector<const char*> parameterNames() const override { return {"s3"}; }
  bool evaluate(int, const double* p, GraspConfiguration* out) const override {
    if (!s3_.contains(p[0], options_.tolerance)) return false;
    out->grasp_case = graspCase();
    out->q = Configuration({base_.k1, k2_, k3_}, {base_.s1, s2_, p[0]});
    out->pair = pair_;
    if (!arm_->admits(out->q, options_.tolerance)) return false;
    fillGeometry(out, 2);
    return true;
  }
  GraspConfiguration representative() const override {
    const double p[1] = {0.5 * (s3_.min + s3_.max)};
    return feasibleAt(*this, 0, p, "grasp family: representative infeasible");
  }

 private:
  std::shared_ptr<const Arm> arm_;
  BaseArc base_;
  double k2_, s2_, k3_;
  Range s3_;
  GraspOptions options_;
  int pair_;
};

}  // namespace

GraspFamilyPtr makePairFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& base,
                              double k2, double s2, double k3, const Range& s3,
                              const GraspOptions& options, int pair) {
  return std::make_shared<PairFamily>(grasp_case, std::move(arm), base, k2, s2, k3, s3, options,
                                      pair);
}

}  // namespace cgrasp::detail
