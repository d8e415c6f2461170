// The family of one of cases 1-4 over (kappa1, s1, s3) on both wrap directions: kappa2
// and s2 follow in closed form (solveTangentCase), s3 is free in the wrap interval.
#include <algorithm>
#include <cmath>

#include "TangentCases.h"

namespace cgrasp::detail {

namespace {

class TangentFamily : public GraspFamily {
 public:
  TangentFamily(int grasp_case, std::shared_ptr<const Arm> arm, const ObjectCircle& cir,
                const GraspOptions& options, const Range s3[2], std::vector<ParameterCell> cells,
                std::vector<FeasiblePoint> points)
      : GraspFamily(grasp_case),
        arm_(std::move(arm)),
        cir_(cir),
        options_(options),
        s3_{s3[0], s3[1]},
        points_(std::move(points)) {
    setCells(std::move(cells));
  }
  int dimension() const override { return 3; }
  std::vector<const char*> parameterNames() const override { return {"kappa1", "s1", "s3"}; }

  bool evaluate(int direction, const double* p, GraspConfiguration* out) const override {
    const double sigma = wrapSign(direction);
    const TangentCaseSolution e =
        solveTangentCase(*arm_, cir_, p[0], p[1], sigma, options_.tolerance);
    if (e.status != TangentStatus::kGrasp || e.grasp_case != graspCase()) return false;
    const Range& s3 = s3_[direction];
    if (!s3.contains(p[2], options_.tolerance)) return false;
    out->grasp_case = graspCase();
    out->q = Configuration({p[0], e.kappa2, -sigma / cir_.radius}, {p[1], e.s2, p[2]});
    out->pair = -1;
    if (!arm_->admits(out->q, options_.tolerance)) return false;
    fillGeometry(out, 2);
    return true;
  }

  GraspConfiguration representative() const override {
    // The feasible point found at set-up nearest the centroid of all found, s3 mid-interval.
    double ck = 0.0, cs = 0.0;
    for (const auto& c : points_) {
      ck += c.k1;
      cs += c.s1;
    }
    ck /= static_cast<double>(points_.size());
    cs /= static_cast<double>(points_.size());
    const Range& k1r = arm_->section(0).kappa;
    const Range& s1r = arm_->section(0).length;
    const double wk = std::max(k1r.width(), 1e-12), ws = std::max(s1r.width(), 1e-12);
    const FeasiblePoint* best = &points_.front();
    double best_d = kInf;
    for (const auto& c : points_) {
      const double d = std::pow((c.k1 - ck) / wk, 2) + std::pow((c.s1 - cs) / ws, 2);
      if (d < best_d) {
        best_d = d;
        best = &c;
      }
    }
    const Range& s3 = s3_[best->direction];
    const double p[3] = {best->k1, best->s1, 0.5 * (s3.min + s3.max)};
    return feasibleAt(*this, best->direction, p, "grasp family: corner not feasible");
  }

 private:
  std::shared_ptr<const Arm> arm_;
  ObjectCircle cir_;
  GraspOptions options_;
  Range s3_[2];
  std::vector<FeasiblePoint> points_;
};

}  // namespace

GraspFamilyPtr makeTangentFamily(int grasp_case, std::shared_ptr<const Arm> arm,
                                 const ObjectCircle& cir, const GraspOptions& options,
                                 const Range s3[2], std::vector<ParameterCell> cells,
                                 std::vector<FeasiblePoint> points) {
  return std::make_shared<TangentFamily>(grasp_case, std::move(arm), cir, options, s3,
                                         std::move(cells), std::move(points));
}

}  // namespace cgrasp::detail
