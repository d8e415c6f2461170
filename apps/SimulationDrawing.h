/// \file SimulationDrawing.h
/// Pictures of a physics run: the arm and objects from above and from the side at the
/// key moments (SVG), and the target's height, slip and grip force over time (PNG, drawn
/// by matplotlib).
#pragma once

#include <string>

#include "cgrasp/physics/GraspSimulation.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

/// One column per snapshot: the top view above, the side view (x against height) below.
void writeSimulationSvg(const Scene& scene, const SimulationResult& result,
                        const std::string& path);

/// Runs python3 with matplotlib; throws InputError naming the file when it cannot.
void writeSimulationPlot(const SimulationResult& result, const SimulationOptions& options,
                         const std::string& path);

}  // namespace cgrasp::cli
