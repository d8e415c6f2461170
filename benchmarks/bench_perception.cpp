// Detection on a 640x480 Kinect-like frame of the example scene (paper, Table II: 180 ms for
// object detection), and its parts.
#include <benchmark/benchmark.h>

#include "cgrasp/perception/ConvexHull.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/ObjectDetector.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

const std::string kData = std::string(CGRASP_SOURCE_DIR) + "/data";

struct Frame {
  CameraModel camera = loadCamera(kData + "/cameras/kinect_overhead.yaml");
  DepthImage depth;
  explicit Frame(double noise) {
    const Scene scene = loadScene(kData + "/scenes/example.yaml");
    RenderOptions ro;
    ro.noise_sigma = noise;
    ro.dropout = noise > 0.0 ? 0.05 : 0.0;
    depth = renderDepth(camera, extrude(scene.objects, 0.1), ro);
  }
};

void detect(benchmark::State& state, double noise, TableModel model) {
  const Frame frame(noise);
  DetectionOptions o;
  o.table = model;
  // One detector per camera, as a perception loop keeps it: the rays and buffers are made once.
  ObjectDetector detector(frame.camera, o);
  DetectionTiming sum;
  size_t objects = 0;
  for (auto _ : state) {
    const DetectionResult r = detector.detect(frame.depth);
    benchmark::DoNotOptimize(r.objects.data());
    objects = r.objects.size();
    sum.back_projection += r.timing.back_projection;
    sum.table_plane += r.timing.table_plane;
    sum.height_filter += r.timing.height_filter;
    sum.clustering += r.timing.clustering;
    sum.merging += r.timing.merging;
    sum.outlines += r.timing.outlines;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["footprint_ms"] = 1e3 * sum.back_projection / n;
  state.counters["plane_ms"] = 1e3 * sum.table_plane / n;
  state.counters["filter_ms"] = 1e3 * sum.height_filter / n;
  state.counters["cluster_ms"] = 1e3 * sum.clustering / n;
  state.counters["merge_ms"] = 1e3 * sum.merging / n;
  state.counters["outline_ms"] = 1e3 * sum.outlines / n;
}

void BM_DetectRansac(benchmark::State& s) {
  detect(s, 0.0, TableModel::Ransac);
}
void BM_DetectRansacNoisy(benchmark::State& s) {
  detect(s, 0.003, TableModel::Ransac);
}
void BM_DetectCalibrated(benchmark::State& s) {
  detect(s, 0.0, TableModel::Calibrated);
}

void BM_CameraSetup(benchmark::State& state) {
  const CameraModel camera = loadCamera(kData + "/cameras/kinect_overhead.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(PixelRays(camera).x(0));
}

void BM_RenderDepth(benchmark::State& state) {
  const CameraModel camera = loadCamera(kData + "/cameras/kinect_overhead.yaml");
  const Scene scene = loadScene(kData + "/scenes/example.yaml");
  const auto prisms = extrude(scene.objects, 0.1);
  for (auto _ : state) benchmark::DoNotOptimize(renderDepth(camera, prisms).depth.data());
}

}  // namespace

BENCHMARK(BM_DetectRansac)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectRansacNoisy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectCalibrated)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CameraSetup)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderDepth)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
