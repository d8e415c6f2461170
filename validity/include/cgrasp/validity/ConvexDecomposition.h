/// \file ConvexDecomposition.h
/// Splitting a simple polygon into convex parts: ear-clipping triangulation followed by
/// Hertel-Mehlhorn merging (Hertel and Mehlhorn, "Fast triangulation of simple polygons",
/// FCT 1983: drop a diagonal whenever the union stays convex), which leaves at most four
/// times the optimal number of parts. A convex polygon stays one part.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace cgrasp {

/// Convex parts of a simple polygon given counter-clockwise; each part counter-clockwise.
std::vector<std::vector<Eigen::Vector2d>> convexDecomposition(
    const std::vector<Eigen::Vector2d>& ccw_polygon);

}  // namespace cgrasp
