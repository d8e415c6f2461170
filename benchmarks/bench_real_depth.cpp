// The detector on real labelled Kinect frames (../shared/data/real-depth, see its README):
// per frame the units found, the centre and radius errors of their minimum enclosing
// circles, phantoms and the detection time; then the totals against issue 12's targets.
//
//   bench_real_depth [FOLDER] [--runs N]     (FOLDER default: $CGRASP_REAL_DEPTH, else
//                                             <source>/../shared/data/real-depth)
//
// Times are timing.total (from the decoded frame to the objects) of a detector made once per
// camera, the median of N runs per frame (default 21). Exit 0 when every target is met, 1
// when one is not, 2 when the folder has no frames. Matching: RealDepthScore.h.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cgrasp/benchmarks/RealDepthScore.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/ObjectDetector.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string folder_arg;
  int runs = 21;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else {
      folder_arg = a;
    }
  }
  const std::string folder = bench::realDepthFolder(folder_arg, CGRASP_SOURCE_DIR);
  const auto frames = bench::listRealFrames(folder);
  if (frames.empty()) {
    std::fprintf(stderr, "bench_real_depth: %s: no labelled frames (NAME_truth.json)\n",
                 folder.c_str());
    return 2;
  }
  std::printf("frames from %s, %d runs each\n\n", folder.c_str(), runs);
  std::printf(
      "| frame | found/expected | within 5 mm | max centre err (mm) | max radius err (mm) "
      "| phantoms | truncated | median ms | max ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  int expected = 0, found = 0, within1 = 0, within5 = 0, phantoms = 0;
  std::vector<double> medians, all_times;
  double worst_center = 0.0, worst_radius = 0.0;
  try {
    for (const auto& f : frames) {
      const CameraModel camera = loadCamera(f.camera);
      const DepthImage depth = readDepthImage(f.depth, camera.depth_scale);
      const bench::FrameTruth truth = bench::loadFrameTruth(f.truth);
      ObjectDetector detector(camera);
      std::vector<double> times;
      DetectionResult r;
      for (int k = 0; k < runs; ++k) {
        r = detector.detect(depth);
        times.push_back(r.timing.total);
      }
      const bench::FrameScore s = bench::scoreFrame(truth, r);
      int got = 0, trunc = 0;
      double fc = 0.0, fr = 0.0;
      for (const auto& u : s.units) {
        if (!u.found) continue;
        ++got;
        trunc += u.truncated ? 1 : 0;
        fc = std::max(fc, u.center_error);
        fr = std::max(fr, u.radius_error);
      }
      expected += static_cast<int>(truth.units.size());
      found += got;
      within1 += s.within(0.01);
      within5 += s.within(0.005);
      phantoms += s.phantoms;
      worst_center = std::max(worst_center, fc);
      worst_radius = std::max(worst_radius, fr);
      const double med = median(times);
      medians.push_back(med);
      all_times.insert(all_times.end(), times.begin(), times.end());
      std::printf("| %s | %d/%zu | %d | %.1f | %.1f | %d | %d | %.2f | %.2f |\n", f.name.c_str(),
                  got, truth.units.size(), s.within(0.005), 1e3 * fc, 1e3 * fr, s.phantoms, trunc,
                  1e3 * med, 1e3 * *std::max_element(times.begin(), times.end()));
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_real_depth: %s\n", e.what());
    return 2;
  }
  const double frac1 = static_cast<double>(within1) / expected;
  const double frac5 = static_cast<double>(within5) / expected;
  const double med = median(medians);
  const double worst = *std::max_element(all_times.begin(), all_times.end());
  std::printf(
      "\n%zu frames, %d units: %d found; within 1 cm %d (%.1f %%, target >= 95 %%), "
      "within 5 mm %d (%.1f %%, target >= 90 %%); worst centre %.1f mm, radius %.1f mm; "
      "%d phantoms (target 0)\n",
      frames.size(), expected, found, within1, 100 * frac1, within5, 100 * frac5,
      1e3 * worst_center, 1e3 * worst_radius, phantoms);
  std::printf("detection time: median %.2f ms (target < 5 ms), max %.2f ms over %zu runs\n",
              1e3 * med, 1e3 * worst, all_times.size());
  const bool met = frac1 >= 0.95 && frac5 >= 0.90 && phantoms == 0 && med < 0.005;
  std::printf("targets %s\n", met ? "met" : "NOT met");
  return met ? 0 : 1;
}
