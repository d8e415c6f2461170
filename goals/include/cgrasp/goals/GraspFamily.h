/// \file GraspFamily.h
/// A set of grasping configurations of one case that a program can sample uniformly and
/// enumerate: a box-shaped parameter domain (cells), a closed-form map from parameters to
/// a configuration, and rejection of the parameters that fail a check.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <random>
#include <vector>

#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// One grasping configuration (paper, Sec. II-B) with its geometry.
struct GraspConfiguration {
  int grasp_case = 0;  ///< 1..10, CONVENTIONS.md §4
  Configuration q;
  /// Base p0 and the section tips p1, p2, p3 (x, z).
  std::array<Eigen::Vector2d, 4> points{};
  /// Tangent points between section circles: p1 (C1-C2) and, except in cases 5-6, p2
  /// (C2-C3; v1 in cases 7-10). `tangent_count` says how many are meaningful.
  std::array<Eigen::Vector2d, 2> tangent_points{};
  int tangent_count = 0;
  /// Wrap direction around the object circle of section 3: +1 when kappa3 > 0 (the arm
  /// turns counter-clockwise in (x, z)), -1 clockwise.
  int wrap_direction = 0;
  /// Index of the circle pair (cases 7-10 from a polygon) or -1.
  int pair = -1;
};

/// A box of parameters (up to 3) on one branch ("sheet") of a family's closed form.
struct ParameterCell {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
  int sheet = 0;
  double weight = 1.0;  ///< measure of the box (product of widths; 1 for a point)
};

/// A family of grasping configurations of one case: cases 1-4 over (kappa1, s1, s3) on
/// two branches; cases 5-6 over (s2, s3); cases 7-10 over s3. Immutable after
/// construction, so sampling from several threads is safe given one RNG per thread.
class GraspFamily {
 public:
  virtual ~GraspFamily() = default;

  int graspCase() const { return case_; }
  /// Number of free parameters (3, 2 or 1).
  virtual int dimension() const = 0;
  /// Names of the free parameters, e.g. {"kappa1", "s1", "s3"}.
  virtual std::vector<const char*> parameterNames() const = 0;
  /// The configuration at `params` (dimension() values) on branch `sheet`, when it
  /// passes every check (ranges, coupled limits, wrap, tangency pattern of the case).
  virtual bool evaluate(int sheet, const double* params, GraspConfiguration* out) const = 0;

  /// True when construction found no feasible configuration.
  bool empty() const { return cells_.empty(); }
  /// The cells sampling draws from; their union contains the whole family (for cases 1-4,
  /// by the set-up's bounds: see GraspCases.h).
  const std::vector<ParameterCell>& cells() const { return cells_; }

  /// A configuration drawn uniformly (in parameter measure) from the family, by
  /// rejection inside the cells. False after `max_tries` rejections or when empty.
  bool sample(std::mt19937_64& rng, GraspConfiguration* out, int max_tries = 256) const;
  /// A representative configuration: the centre of the family's feasible parameters
  /// for cases 5-10, for cases 1-4 the feasible point found at set-up nearest the centroid of
  /// all found.
  virtual GraspConfiguration representative() const = 0;
  /// Up to k configurations spread over the family (farthest-point selection among
  /// deterministic samples, the representative first). Each sample gives up after 16
  /// rejections, so fewer come back from a family that is thin in its cells (the goals of
  /// 300 generated scenes hold 51 of their 64 on average), and at most one from a point
  /// family.
  std::vector<GraspConfiguration> enumerate(int k, std::uint64_t seed = 1) const {
    return enumerate(k, seed, 12, 16);
  }
  /// The same selection among `per_pick` x k + `extra` deterministic samples (the default
  /// above uses 12 and 16; fewer is cheaper and spreads a little less evenly).
  std::vector<GraspConfiguration> enumerate(int k, std::uint64_t seed, int per_pick,
                                            int extra) const;

 protected:
  explicit GraspFamily(int grasp_case) : case_(grasp_case) {}
  void setCells(std::vector<ParameterCell> cells);

 private:
  int case_;
  std::vector<ParameterCell> cells_;
  std::vector<double> cumulative_;
};

using GraspFamilyPtr = std::shared_ptr<const GraspFamily>;

/// The lengths section `spec` admits at curvature kappa: its length range cut by the
/// coupled kappa-length polygon. Empty (min > max) when none.
Range admissibleLengths(const SectionSpec& spec, double kappa);

}  // namespace cgrasp
