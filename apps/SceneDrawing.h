/// \file SceneDrawing.h
/// Draws a scene's objects (and grasp circles) onto an SvgCanvas.
#pragma once

#include "SvgCanvas.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

/// Every object's outline, the target in orange, the others grey, each labelled by id.
void drawSceneObjects(SvgCanvas& canvas, const Scene& scene);
/// An object circle as a dashed green circle.
void drawObjectCircle(SvgCanvas& canvas, const ObjectCircle& circle);
/// A square window (centre, half-width) holding the scene's objects, the base and
/// `points` (e.g. the backbone along a path), with a margin.
std::pair<Eigen::Vector2d, double> sceneWindow(const Scene& scene,
                                               const std::vector<Eigen::Vector2d>& points = {});

}  // namespace cgrasp::cli
