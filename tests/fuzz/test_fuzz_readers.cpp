// Every reader of user files, fed thousands of mutated inputs in process (and under ASan
// and UBSan in CI): each input either parses or is rejected with a one-line InputError;
// nothing else is thrown, nothing crashes, and no input takes long. A watchdog thread
// aborts the run (naming the reader) if one input takes more than 30 s, so a hang fails
// at once instead of at CTest's timeout.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/ConfigurationFile.h"
#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/CameraInfo.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/validity/Scene.h"

using namespace cgrasp;

namespace {
const std::string kSource = CGRASP_SOURCE_DIR;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t mutationsPerReader() {
  const char* env = std::getenv("CGRASP_FUZZ_INPUTS");
  return env ? static_cast<size_t>(std::strtoull(env, nullptr, 10)) : 10000;
}

/// Mutations that keep much of the structure (so that deep code runs) and values that
/// readers must refuse: specials, huge and tiny numbers, lost punctuation.
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string operator()(const std::string& seed_text) {
    std::string s = seed_text;
    const int rounds = 1 + static_cast<int>(rng_() % 4);
    for (int r = 0; r < rounds && !s.empty(); ++r) mutateOnce(s);
    return s;
  }

 private:
  size_t pos(const std::string& s) { return static_cast<size_t>(rng_() % (s.size() + 1)); }

  void mutateOnce(std::string& s) {
    static const char* const tokens[] = {"nan",
                                         ".nan",
                                         "inf",
                                         "-.inf",
                                         "1e308",
                                         "1e3083",
                                         "-1e-320",
                                         "9.99e21",
                                         "0",
                                         "-0",
                                         "[",
                                         "]",
                                         "{",
                                         "}",
                                         ",",
                                         ":",
                                         "- ",
                                         "\n",
                                         "\"",
                                         "'",
                                         "#",
                                         "&a",
                                         "*a",
                                         "!!binary",
                                         "[]",
                                         "{}",
                                         "null",
                                         "true",
                                         "[1, 2]",
                                         "{kappa: [0]}",
                                         "18446744073709551617",
                                         "\t",
                                         "\x00",
                                         "\xff",
                                         "P5",
                                         "P2",
                                         "Pf",
                                         "65535",
                                         "-1",
                                         "99999999"};
    switch (rng_() % 8) {
      case 0:  // flip a bit
        if (!s.empty()) s[pos(s) % s.size()] ^= static_cast<char>(1u << (rng_() % 8));
        break;
      case 1:  // delete a range
        if (!s.empty()) {
          const size_t at = pos(s) % s.size();
          s.erase(at, 1 + rng_() % 16);
        }
        break;
      case 2: {  // duplicate a range
        const size_t at = pos(s);
        const std::string piece = s.substr(at, 1 + rng_() % 32);
        s.insert(pos(s), piece);
        break;
      }
      case 3:  // a token in
        s.insert(pos(s), tokens[rng_() % (sizeof tokens / sizeof *tokens)]);
        break;
      case 4: {  // a number replaced by a token
        const size_t at = s.find_first_of("0123456789", pos(s));
        if (at == std::string::npos) break;
        const size_t end = s.find_first_not_of("0123456789.e-", at);
        s.replace(at, (end == std::string::npos ? s.size() : end) - at, tokens[rng_() % 10]);
        break;
      }
      case 5:  // truncate
        s.resize(pos(s));
        break;
      case 6:  // a random byte
        s.insert(pos(s), 1, static_cast<char>(rng_()));
        break;
      default: {  // swap two lines
        const size_t a = s.find('\n', pos(s)), b = s.find('\n', pos(s));
        if (a == std::string::npos || b == std::string::npos || a == b) break;
        const size_t lo = std::min(a, b), hi = std::max(a, b);
        const size_t lo_end = s.find('\n', lo + 1);
        if (lo_end == std::string::npos || lo_end > hi) break;
        const std::string line = s.substr(lo + 1, lo_end - lo);
        s.erase(lo + 1, lo_end - lo);
        s.insert(std::min(hi - line.size() + 1, s.size()), line);
      }
    }
  }

  std::mt19937_64 rng_;
};

/// Runs `parse` on `count` mutations of each seed; counts what parsed.
struct FuzzStats {
  size_t parsed = 0, rejected = 0;
};

FuzzStats fuzz(const std::string& reader, const std::vector<std::string>& seeds,
               const std::function<void(const std::string&)>& parse, std::uint64_t seed) {
  Mutator mutate(seed);
  FuzzStats stats;
  std::atomic<long long> started_ms{-1};
  std::atomic<bool> done{false};
  auto nowMs = [] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  std::thread watchdog([&] {
    while (!done.load()) {
      const long long s = started_ms.load();
      if (s >= 0 && nowMs() - s > 30000) {
        std::cerr << "fuzz: one " << reader << " input ran for more than 30 s\n";
        std::abort();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a watchdog's period
    }
  });
  const size_t total = mutationsPerReader();
  for (size_t k = 0; k < total; ++k) {
    const std::string input = mutate(seeds[k % seeds.size()]);
    started_ms = nowMs();
    try {
      parse(input);
      ++stats.parsed;
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.find('\n') != std::string::npos || what.empty()) {
        done = true;
        watchdog.join();
        FAIL(reader << ": a rejection of more than one line: " << what);
      }
      ++stats.rejected;
    } catch (const std::exception& e) {
      done = true;
      watchdog.join();
      FAIL(reader << ": not an InputError (" << typeid(e).name() << "): " << e.what()
                  << "\ninput:\n"
                  << input);
    }
    started_ms = -1;
  }
  done = true;
  watchdog.join();
  return stats;
}
}  // namespace

TEST_CASE("fuzz: scene files") {
  std::vector<std::string> seeds;
  for (const char* name :
       {"example.yaml", "op1_grasp_lift.yaml", "op2_avoid_two.yaml", "op3_grasp_avoid.yaml"}) {
    seeds.push_back(readFile(kSource + "/data/scenes/" + name));
  }
  const std::string dir = kSource + "/data/scenes";
  const FuzzStats s = fuzz(
      "scene", seeds, [&](const std::string& text) { parseScene(text, "scene.yaml", dir); }, 1);
  CHECK(s.parsed > 0);
  CHECK(s.rejected > 0);
}

TEST_CASE("fuzz: arm files") {
  const std::vector<std::string> seeds = {
      builtinArmYaml("octarm"),
      "name: spatial\nsections:\n  - {kappa: [-2, 2], length: [0.2, 0.4], radius: 0.03, "
      "phi: [-3, 3], time_constant: 0.1, dead_time: 0.02}\n  - {kappa: [0, 5], length: [0.2, "
      "0.4], radius: 0.02, coupled_limits: [[0, 0.2], [5, 0.2], [5, 0.3], [0, 0.4]]}\n"};
  const FuzzStats s = fuzz(
      "arm", seeds, [](const std::string& text) { parseArm(text, "arm.yaml"); }, 2);
  CHECK(s.parsed > 0);
  CHECK(s.rejected > 0);
}

TEST_CASE("fuzz: camera files") {
  const std::vector<std::string> seeds = {
      readFile(kSource + "/data/cameras/kinect_overhead.yaml"),
      "width: 320\nheight: 240\nintrinsics: {fx: 300, fy: 300, cx: 159.5, cy: 119.5}\n"
      "extrinsics:\n  look_at: {eye: [0.5, 1.0, 0.2], target: [0, 0, 0.7], up: [0, 1, 0]}\n"
      "depth_scale: 0.001\ndepth_range: [0.3, 3]\n"};
  const FuzzStats s = fuzz(
      "camera", seeds,
      [](const std::string& text) { perception::parseCamera(text, "camera.yaml"); }, 3);
  CHECK(s.parsed > 0);
  CHECK(s.rejected > 0);
  const std::vector<std::string> info = {
      "image_width: 640\nimage_height: 480\ncamera_name: depth\n"
      "camera_matrix: {rows: 3, cols: 3, data: [570.3, 0, 319.5, 0, 570.3, 239.5, 0, 0, 1]}\n"
      "distortion_model: plumb_bob\n"
      "distortion_coefficients: {rows: 1, cols: 5, data: [-0.2, 0.05, 0.001, 0, 0]}\n"
      "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
      "projection_matrix: {rows: 3, cols: 4, data: [570, 0, 319.5, 0, 0, 570, 239.5, 0, 0, 0, "
      "1, 0]}\n"};
  const FuzzStats i = fuzz(
      "camera_info", info,
      [](const std::string& text) { perception::parseCameraInfo(text, "info.yaml"); }, 7);
  CHECK(i.parsed > 0);
  CHECK(i.rejected > 0);
}

TEST_CASE("fuzz: configuration and path JSON") {
  const Arm arm = loadArm("octarm");
  const std::vector<std::string> seeds = {
      R"([{"kappa": [0.0, 3.5, 0.0], "length": [0.30, 0.30, 0.40]},
          {"kappa": [1.0, 3.6, 4.0], "length": [0.35, 0.35, 0.45], "phi": [0, 0, 0]}])",
      R"({"status": "exact", "planner": "GraspConnect", "planning_time": 0.001,
          "path": [{"kappa": [-1.8, 3.3, -4.0], "length": [0.30, 0.28, 0.35]},
                   {"kappa": [0.5, 3.4, 6.0], "length": [0.33, 0.3, 0.4]}]})"};
  const FuzzStats s = fuzz(
      "configurations", seeds,
      [&](const std::string& text) { parseConfigurations(text, "path.json", arm); }, 4);
  CHECK(s.parsed > 0);
  CHECK(s.rejected > 0);
}

TEST_CASE("fuzz: depth and colour images") {
  // Small real images as seeds: a rendered 16-bit PGM and PNG, a PFM, an ASCII PGM, a PPM
  // and a colour PNG (libpng's errors come back by longjmp: mutations exercise that path).
  perception::DepthImage depth(6, 4);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 6; ++u) depth.at(u, v) = 0.8 + 0.01 * u + 0.1 * v;
  const std::string pgm_path = std::string(CGRASP_BINARY_DIR) + "/fuzz_seed.pgm";
  const std::string pfm_path = std::string(CGRASP_BINARY_DIR) + "/fuzz_seed.pfm";
  perception::writeDepthPgm(pgm_path, depth, 0.001);
  perception::writeDepthPfm(pfm_path, depth);
  const std::string png_path = std::string(CGRASP_BINARY_DIR) + "/fuzz_seed.png";
  perception::writeDepthPng(png_path, depth, 0.001);
  const std::vector<std::string> seeds = {readFile(pgm_path), readFile(pfm_path),
                                          readFile(png_path),
                                          "P2\n# ascii\n3 2\n4000\n0 1000 2500\n1 2 3\n"};
  const FuzzStats s = fuzz(
      "depth image", seeds,
      [](const std::string& bytes) { perception::parseDepthImage(bytes, "depth.pgm", 0.001); }, 5);
  CHECK(s.parsed > 0);
  CHECK(s.rejected > 0);
  perception::RgbImage rgb(3, 2);
  rgb.at(1, 1) = {10, 200, 30};
  const std::string rgb_path = std::string(CGRASP_BINARY_DIR) + "/fuzz_seed_rgb.png";
  perception::writePng(rgb_path, rgb);
  const std::vector<std::string> colour = {"P6\n2 2\n255\n" + std::string(12, '\x7f'),
                                           "P3\n2 1\n255\n1 2 3 4 5 6\n", readFile(rgb_path)};
  const FuzzStats c = fuzz(
      "colour image", colour,
      [](const std::string& bytes) { perception::parseColorImage(bytes, "colour.png"); }, 6);
  CHECK(c.parsed > 0);
  CHECK(c.rejected > 0);
}
