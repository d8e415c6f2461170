#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "HandPng.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/Image.h"
#include "support/TempFiles.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

std::string tempPath(const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)).string();
  cgrasp::test::removeAtExit(path);
  return path;
}

std::string depthError(const std::string& bytes) {
  try {
    parseDepthImage(bytes, "depth.png", 0.001);
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find('\n') == std::string::npos);
    return m;
  }
  return "";
}

}  // namespace

TEST_CASE("A 16-bit PNG assembled by hand reads as value x depth_scale, 0 as no reading") {
  // 3x2, values chosen to exercise both bytes of each sample (big-endian in the file).
  const std::vector<std::uint16_t> mm = {0, 1, 600, 1234, 65535, 258};
  const std::string png = test::handPng(3, 2, 1, 16, mm);
  const DepthImage d = parseDepthImage(png, "hand.png", 0.001);
  REQUIRE(d.width == 3);
  REQUIRE(d.height == 2);
  CHECK(d.at(0, 0) == 0.0);
  CHECK(d.at(1, 0) == Approx(0.001));
  CHECK(d.at(2, 0) == Approx(0.600));
  CHECK(d.at(0, 1) == Approx(1.234));
  CHECK(d.at(1, 1) == Approx(65.535));
  CHECK(d.at(2, 1) == Approx(0.258));
  CHECK(d.validCount() == 5);
  // Another scale (RealSense D4xx: 0.1 mm per unit).
  CHECK(parseDepthImage(png, "hand.png", 0.0001).at(2, 0) == Approx(0.06));
}

TEST_CASE("16-bit PNG depth and 8-bit PNG colour round-trip through the writers") {
  DepthImage d(4, 3);
  d.at(0, 0) = 0.5004;  // rounds to 500 mm
  d.at(3, 2) = 2.0;
  d.at(1, 1) = 70.0;  // beyond 65535 mm: stored as no reading, as a sensor would
  const std::string path = tempPath("depth_rt.png");
  writeDepthImage(path, d, 0.001);  // by extension
  const DepthImage back = readDepthImage(path, 0.001);
  CHECK(back.at(0, 0) == Approx(0.500));
  CHECK(back.at(3, 2) == Approx(2.0));
  CHECK(back.at(1, 1) == 0.0);
  CHECK(back.validCount() == 2);

  RgbImage rgb(2, 2);
  rgb.at(0, 0) = {255, 0, 7};
  rgb.at(1, 1) = {1, 128, 254};
  const std::string cpath = tempPath("rgb_rt.png");
  writeColorImage(cpath, rgb);
  const RgbImage cback = readColorImage(cpath);
  CHECK(cback.pixels == rgb.pixels);
  std::filesystem::remove(path);
  std::filesystem::remove(cpath);
}

TEST_CASE("Colour PNG assembled by hand; grey PNG replicates; PPM still reads") {
  const std::string png = test::handPng(2, 1, 3, 8, {10, 20, 30, 200, 100, 0});
  const RgbImage c = parseColorImage(png, "rgb.png");
  CHECK(c.at(0, 0) == std::array<std::uint8_t, 3>{10, 20, 30});
  CHECK(c.at(1, 0) == std::array<std::uint8_t, 3>{200, 100, 0});
  const RgbImage g = parseColorImage(test::handPng(1, 1, 1, 8, {77}), "grey.png");
  CHECK(g.at(0, 0) == std::array<std::uint8_t, 3>{77, 77, 77});
  CHECK(parseColorImage("P6\n1 1\n255\nabc", "c.ppm").at(0, 0)[1] == 'b');
  CHECK_THROWS_WITH(parseColorImage("GIF89a", "c.gif"),
                    Catch::Contains("c.gif") && Catch::Contains("not a colour image"));
}

TEST_CASE("Bad PNG depth files are one-line InputErrors naming the file") {
  const std::string good = test::handPng(4, 4, 1, 16, std::vector<std::uint16_t>(16, 1000));
  CHECK_THAT(depthError(good.substr(0, good.size() / 2)),
             Catch::Contains("depth.png") && Catch::Contains("corrupt PNG"));
  CHECK_THAT(depthError(good.substr(0, 12)), Catch::Contains("depth.png"));
  std::string bad_crc = good;
  bad_crc[30] = static_cast<char>(bad_crc[30] ^ 0x55);  // inside IHDR: its CRC fails
  CHECK_THAT(depthError(bad_crc), Catch::Contains("corrupt PNG"));
  // 8-bit grey cannot hold millimetres; colour is not depth.
  CHECK_THAT(depthError(test::handPng(2, 2, 1, 8, {1, 2, 3, 4})),
             Catch::Contains("8-bit PNG") && Catch::Contains("16-bit single-channel"));
  CHECK_THAT(depthError(test::handPng(1, 1, 3, 16, {1, 2, 3})), Catch::Contains("3 channel"));
  CHECK_THAT(depthError("\x89PNG\r\n\x1a\n"), Catch::Contains("depth.png"));
  // Six rows of data under a header of four: libpng only warned, and two rows were dropped.
  CHECK_THAT(depthError(test::handPng(4, 6, 1, 16, std::vector<std::uint16_t>(24, 1000), 4)),
             Catch::Contains("depth.png: corrupt PNG") && Catch::Contains("Too much image data"));
  CHECK(depthError(test::handPng(4, 6, 1, 16, std::vector<std::uint16_t>(24, 1000), 6)).empty());
  CHECK_THROWS_WITH(readDepthImage("/nonexistent/d.png", 0.001),
                    Catch::Contains("/nonexistent/d.png"));
}
