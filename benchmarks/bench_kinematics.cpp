// Forward-kinematics cost per configuration (issue: under 100 ns, planar 3 sections,
// tips only). Configurations are drawn in range beforehand so only kinematics is timed.
#include <benchmark/benchmark.h>

#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

namespace {
std::vector<cgrasp::Configuration> randomConfigurations(size_t n) {
  const cgrasp::Arm arm = cgrasp::loadArm("octarm");
  std::mt19937 rng(1);
  std::vector<cgrasp::Configuration> out;
  for (size_t k = 0; k < n; ++k) {
    cgrasp::Configuration q(arm.sectionCount());
    for (int i = 0; i < arm.sectionCount(); ++i) {
      const auto& s = arm.section(i);
      q.kappa[i] = std::uniform_real_distribution<double>(s.kappa.min, s.kappa.max)(rng);
      q.length[i] = std::uniform_real_distribution<double>(s.length.min, s.length.max)(rng);
    }
    out.push_back(q);
  }
  return out;
}

const std::vector<cgrasp::Configuration>& configurations() {
  static const auto qs = randomConfigurations(1024);
  return qs;
}

void BM_PlanarTips(benchmark::State& state) {
  const auto& qs = configurations();
  cgrasp::PlanarPose tips[cgrasp::kMaxSections + 1];
  size_t k = 0;
  for (auto _ : state) {
    cgrasp::planarTips(qs[k++ & 1023], tips);
    benchmark::DoNotOptimize(tips);
  }
}
BENCHMARK(BM_PlanarTips);

void BM_SpatialTips(benchmark::State& state) {
  const auto& qs = configurations();
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cgrasp::spatialTips(qs[k++ & 1023]));
}
BENCHMARK(BM_SpatialTips);

void BM_DisplacementBound(benchmark::State& state) {
  const auto& qs = configurations();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cgrasp::displacementBound(qs[k & 1023], qs[(k + 1) & 1023]));
    ++k;
  }
}
BENCHMARK(BM_DisplacementBound);
}  // namespace

BENCHMARK_MAIN();
