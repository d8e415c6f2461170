/// \file TangentPairs.h
/// The appendix's tighter wrap: pairs of internally tangent object circles.
///
/// cir1 is the polygon's minimum enclosing circle (centre c1, radius r1). For a vertex
/// v1 on cir1 and a vertex v2 inside it, cir2 is the circle internally tangent to cir1
/// at v1 that passes through v2: its centre lies on segment v1-c1 at distance
///   t = |v2 - v1|^2 / (2 (v2 - v1) . u),   u = (c1 - v1) / r1,
/// from v1 (the point equidistant from v1 and v2), and t = r2 < r1.
///
/// Which pairs are kept. All circles tangent at v1 are nested (larger t contains
/// smaller), so cir2 through v2 contains exactly the vertices v with t(v) <= t(v2). The
/// section on cir2 starts at v1 and winds around cir2, which with a wrap of up to half a
/// turn covers one side of the diameter line v1-c1: the side of v2. The wrap is only
/// tight without pressing into the object if cir2 contains every vertex strictly on
/// that side. So by default (TangentPairRule::kBounding) each (v1, side) keeps one pair,
/// the vertex with the largest t on that side, and none when a vertex of cir1 lies on
/// that side (cir2 would be cir1). Vertices on the line itself are ignored: the half
/// turn on cir2 meets the line only at v1 and its antipode. TangentPairRule::kAll
/// lists every (v1, v2) of the appendix literally, partially bounding or not.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/goals/ObjectCircle.h"

namespace cgrasp {

/// Two internally tangent object circles of a polygon (paper, appendix).
struct TangentPair {
  ObjectCircle cir1;                             ///< the minimum enclosing circle
  ObjectCircle cir2;                             ///< the smaller, partially bounding circle
  Eigen::Vector2d v1 = Eigen::Vector2d::Zero();  ///< tangent point, a vertex on cir1
  Eigen::Vector2d v2 = Eigen::Vector2d::Zero();  ///< the vertex cir2 passes through
  int v1_index = -1;                             ///< indices into the polygon
  int v2_index = -1;
};

enum class TangentPairRule {
  kBounding,  ///< cir2 contains every vertex on v2's side of line v1-c1 (default)
  kAll,       ///< every (v1 on cir1, v2 off cir1) pair of the appendix
};

/// Relative tolerance (of r1) within which a vertex counts as on cir1.
constexpr double kOnCircleTolerance = 1e-9;

/// The tangent pairs of a polygon given its minimum enclosing circle. O(n) per vertex on
/// cir1 (there are usually two or three). Duplicate vertices give no duplicate pairs.
std::vector<TangentPair> tangentPairs(const std::vector<Eigen::Vector2d>& polygon,
                                      const ObjectCircle& cir1,
                                      TangentPairRule rule = TangentPairRule::kBounding);

/// As above, computing the minimum enclosing circle first (InputError if degenerate).
std::vector<TangentPair> tangentPairs(const std::vector<Eigen::Vector2d>& polygon,
                                      TangentPairRule rule = TangentPairRule::kBounding);

}  // namespace cgrasp
