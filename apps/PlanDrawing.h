/// \file PlanDrawing.h
/// The picture of a plan that `cgrasp plan --svg` and `cgrasp demo` write: the scene seen
/// from above with the grasp circles and arm snapshots along the path, and the grasp.
#pragma once

#include <string>

#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

/// Two panels: the path (titled `title`) and the grasping configuration. Needs an exact
/// plan (two or more waypoints, one or more circles). Throws InputError on a write failure.
void drawPlanFigure(const std::string& file, const Scene& scene, const PlanResult& result,
                    const std::string& title);

}  // namespace cgrasp::cli
