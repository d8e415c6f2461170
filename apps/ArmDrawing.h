/// \file ArmDrawing.h
/// Draws arm configurations onto an SvgCanvas in the paper's colours.
#pragma once

#include "SvgCanvas.h"
#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp::cli {

/// The backbone of each section, coloured by section, with its tube as a pale band.
void drawArm(SvgCanvas& canvas, const Arm& arm, const Configuration& q, double opacity = 1.0);

}  // namespace cgrasp::cli
