/// \file RealDepthScore.h
/// Scoring the detector on real labelled depth frames (the mOSD frames described in
/// ../shared/data/real-depth/README.md, read from a folder, never copied into the project):
/// each frame NAME has NAME_depth.png, NAME_camera.yaml and NAME_truth.json, whose `units`
/// are what a footprint detector should report and whose `near` lists units that may be
/// reported merged or apart.
///
/// Matching (docs/BENCHMARKS.md, Perception): a detection matches a truth unit when the centre
/// of its minimum enclosing circle lies inside the unit's circle; pairs are taken greedily by
/// increasing centre distance, one detection per unit. A detection left over that lies inside
/// the circle of a unit `near` one it matched is that pair reported merged: both units are
/// then scored against the MEC of their joined outlines. A unit is found within a tolerance
/// when both the centre error and the radius error are at most it; a detection that matches
/// no unit is a phantom.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/perception/ObjectDetector.h"

namespace cgrasp::bench {

struct TruthUnit {
  std::string id;
  std::vector<Eigen::Vector2d> polygon;
  ObjectCircle circle;
  double height = 0.0;
};

struct FrameTruth {
  std::string scene;
  std::vector<TruthUnit> units;
  /// Groups of unit ids that may be reported merged or apart.
  std::vector<std::vector<std::string>> near;
};

/// One labelled frame's files.
struct RealFrame {
  std::string name, depth, camera, truth;
};

/// The frames in `folder` (every NAME_truth.json with its depth and camera files), sorted by
/// name; empty when the folder does not exist.
std::vector<RealFrame> listRealFrames(const std::string& folder);
/// The data folder: `argument` if not empty, else $CGRASP_REAL_DEPTH, else
/// <source dir>/../shared/data/real-depth.
std::string realDepthFolder(const std::string& argument, const std::string& source_dir);

/// Reads a truth file. Throws InputError naming the file and key.
FrameTruth loadFrameTruth(const std::string& path);

struct UnitScore {
  std::string unit;
  bool found = false;   ///< some detection matched it
  bool merged = false;  ///< scored jointly with a `near` unit
  std::string detection;
  double center_error = 0.0, radius_error = 0.0;  ///< of the MEC, m
  bool truncated = false;
};

struct FrameScore {
  std::vector<UnitScore> units;
  int detections = 0;
  int phantoms = 0;
  int within(double tolerance) const;
};

/// Matches the detections to the units as the file comment says.
FrameScore scoreFrame(const FrameTruth& truth, const perception::DetectionResult& result);

}  // namespace cgrasp::bench
