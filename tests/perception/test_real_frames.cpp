// The detector on the real labelled Kinect frames of ../shared/data/real-depth (or
// $CGRASP_REAL_DEPTH). They are not part of the repository (their licence), so the test
// passes with a warning where they are absent, as on a fresh clone in CI.
#include <catch2/catch.hpp>

#include "cgrasp/benchmarks/RealDepthScore.h"
#include "cgrasp/perception/ObjectDetector.h"

using namespace cgrasp;
using namespace cgrasp::perception;

TEST_CASE("Real frames: 95 % of the units within 1 cm, 90 % within 5 mm, no phantoms") {
  const std::string folder = bench::realDepthFolder("", CGRASP_SOURCE_DIR);
  const auto frames = bench::listRealFrames(folder);
  if (frames.empty()) {
    WARN("no labelled frames in " << folder << ": skipped");
    return;
  }
  int units = 0, within1 = 0, within5 = 0, phantoms = 0;
  for (const auto& f : frames) {
    const CameraModel cam = loadCamera(f.camera);
    const DetectionResult r = detectObjects(readDepthImage(f.depth, cam.depth_scale), cam);
    const bench::FrameScore s = bench::scoreFrame(bench::loadFrameTruth(f.truth), r);
    INFO(f.name << ": " << s.detections << " detections, " << s.phantoms << " phantoms");
    CHECK(r.table.found);
    units += static_cast<int>(s.units.size());
    within1 += s.within(0.01);
    within5 += s.within(0.005);
    phantoms += s.phantoms;
  }
  INFO(units << " units, " << within1 << " within 1 cm, " << within5 << " within 5 mm");
  CHECK(within1 >= 0.95 * units);
  CHECK(within5 >= 0.90 * units);
  CHECK(phantoms == 0);
}
