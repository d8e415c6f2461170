// The last step of ObjectDetector: parts of one object that the image shows apart. An
// object partly hidden behind a nearer one (a flat box behind a tall one shows both ends),
// or a bowl whose rim occludes its inner wall, leaves image components that neither touch on
// the table nor join in the image. Two such parts are joined when their tops are at one
// height and either they meet across missing readings (a rim), or the prism spanning both
// (their joined hull, up to the lower top) is consistent with what the camera saw: every
// point of its top the camera has a reading for is one of the two parts or hidden behind a
// third, nearer object; almost none is seen through (the table or something farther visible
// there), and a good part is hidden.
// Private to the module.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "cgrasp/perception/TablePlane.h"

namespace cgrasp::perception {

struct OcclusionMergeOptions {
  double max_height_difference = 0.015;  ///< m between the two tops
  double max_seen_through = 0.02;        ///< fraction of the samples with evidence seen through
  double min_hidden = 0.1;               ///< fraction that must be hidden behind a third object
  double sample_step = 0.005;            ///< m between samples on the joined hull
};

/// Joins parts of `objects` as described above, and first the parts that `weak_links`
/// (pixel pairs across missing readings, DepthSegmenter) join when their tops are at one
/// height: a rim over a hollow (a bowl's inner wall) fails the prism test, since the camera
/// sees into the hollow. `pixel_object[i]` is the index in `objects` of the object owning
/// pixel i, or -1. The joined object keeps the first part's place; the others are removed.
void mergeOccludedParts(std::vector<DetectedObject>* objects,
                        const std::vector<std::int32_t>& pixel_object,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& weak_links,
                        const DepthImage& depth, const CameraModel& camera, const Plane& plane,
                        const DetectionOptions& detection,
                        const OcclusionMergeOptions& options = {});

}  // namespace cgrasp::perception
