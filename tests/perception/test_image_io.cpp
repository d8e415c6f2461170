#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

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

std::string messageOf(const std::string& bytes, double scale = 0.001) {
  try {
    parseDepthImage(bytes, "img.pgm", scale);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("16-bit PGM depth round-trips in millimetres, 0 meaning no reading") {
  DepthImage d(5, 3);
  d.at(0, 0) = 1.2004;  // rounds to 1200 mm
  d.at(4, 2) = 65.535;  // the largest representable depth
  d.at(2, 1) = 70.0;    // beyond 16 bits: no reading
  d.at(3, 1) = 0.0;
  const std::string path = tempPath("cgrasp_depth_rt.pgm");
  writeDepthPgm(path, d, 0.001);
  const DepthImage r = readDepthImage(path, 0.001);
  REQUIRE(r.width == 5);
  REQUIRE(r.height == 3);
  CHECK(r.at(0, 0) == Approx(1.200).margin(1e-12));
  CHECK(r.at(4, 2) == Approx(65.535).margin(1e-9));
  CHECK(r.at(2, 1) == 0.0);
  CHECK(r.at(3, 1) == 0.0);
  CHECK(r.validCount() == 2);
  // Big-endian on disk whatever the host: 1200 = 0x04B0.
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const size_t data = bytes.size() - 2 * 15;
  CHECK(static_cast<unsigned char>(bytes[data]) == 0x04);
  CHECK(static_cast<unsigned char>(bytes[data + 1]) == 0xB0);
}

TEST_CASE("PFM depth round-trips in metres without quantisation, and ASCII PGM reads") {
  DepthImage d(4, 3);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) d.at(u, v) = 0.5 + 0.1 * u + 0.01 * v;
  d.at(1, 1) = 0.0;
  const std::string path = tempPath("cgrasp_depth_rt.pfm");
  writeDepthImage(path, d, 0.001);
  const DepthImage r = readDepthImage(path, 0.001);
  REQUIRE(r.width == 4);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u)
      CHECK(r.at(u, v) == Approx(d.at(u, v)).margin(1e-6));  // float precision, rows in order

  const DepthImage a = parseDepthImage("P2\n# comment\n3 1\n4000\n0 1000 2500\n", "a.pgm", 0.001);
  CHECK(a.at(0, 0) == 0.0);
  CHECK(a.at(1, 0) == Approx(1.0));
  CHECK(a.at(2, 0) == Approx(2.5));
}

TEST_CASE("Malformed depth images are one-line InputErrors naming the file") {
  CHECK_THAT(messageOf("P6\n1 1\n255\nabc"),
             Catch::Contains("img.pgm") && Catch::Contains("not a depth image"));
  CHECK_THAT(messageOf("P5\n2 2\n65535\n\x01\x02"), Catch::Contains("truncated pixel data"));
  CHECK_THAT(messageOf("P5\n0 2\n65535\n"), Catch::Contains("out of range"));
  CHECK_THAT(messageOf("P5\nx 2\n65535\n"), Catch::Contains("width"));
  CHECK_THAT(messageOf("P5\n1 1\n70000\n\x01\x02"), Catch::Contains("maximum value"));
  CHECK_THAT(messageOf("P2\n2 1\n100\n5 200\n"), Catch::Contains("exceeds the maximum"));
  CHECK_THAT(messageOf("P5\n1 1\n255\n\x01", -1.0), Catch::Contains("depth scale"));
  CHECK_THAT(messageOf(""), Catch::Contains("not a depth image"));
  for (const std::string& m : {messageOf("P5\n2 2\n65535\n\x01\x02"), messageOf("Pf\n1 1\n0\n")}) {
    CHECK(!m.empty());
    CHECK(m.find('\n') == std::string::npos);
  }
  try {
    readDepthImage("/nonexistent/depth.pgm", 0.001);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(),
               Catch::Contains("/nonexistent/depth.pgm") && Catch::Contains("cannot open"));
  }
}

TEST_CASE("PPM colour images round-trip; 16-bit samples scale to 8 bits") {
  RgbImage c(2, 2);
  c.at(0, 0) = {{255, 0, 0}};
  c.at(1, 1) = {{1, 2, 3}};
  const std::string path = tempPath("cgrasp_rgb_rt.ppm");
  writePpm(path, c);
  const RgbImage r = readPpm(path);
  REQUIRE(r.width == 2);
  CHECK(r.at(0, 0) == c.at(0, 0));
  CHECK(r.at(1, 1) == c.at(1, 1));
  CHECK(r.at(1, 0) == c.at(1, 0));
  const RgbImage w = parsePpm(std::string("P6\n1 1\n65535\n\xff\xff\x00\x00\x80\x00", 20), "w.ppm");
  CHECK(int{w.at(0, 0)[0]} == 255);
  CHECK(int{w.at(0, 0)[1]} == 0);
  CHECK(int{w.at(0, 0)[2]} == 128);
  CHECK_THROWS_WITH(parsePpm("P5\n1 1\n255\n\x01", "g.ppm"), Catch::Contains("g.ppm"));
}

TEST_CASE("A PFM written out by hand reads as the format defines it") {
  // PFM: header "Pf", width height, scale (negative: little-endian), then 32-bit floats,
  // rows from the BOTTOM of the image up. Bottom row (v = 1): 1.5, 2.0; top row (v = 0):
  // 0.25 and 0 (no reading). 1.5f = 0x3FC00000, 2.0f = 0x40000000, 0.25f = 0x3E800000.
  const std::string little = std::string("Pf\n2 2\n-1.0\n") +
                             std::string("\x00\x00\xC0\x3F\x00\x00\x00\x40", 8) +
                             std::string("\x00\x00\x80\x3E\x00\x00\x00\x00", 8);
  const DepthImage l = parseDepthImage(little, "hand.pfm", 0.001);
  REQUIRE(l.width == 2);
  REQUIRE(l.height == 2);
  CHECK(l.at(0, 1) == 1.5);
  CHECK(l.at(1, 1) == 2.0);
  CHECK(l.at(0, 0) == 0.25);
  CHECK(l.at(1, 0) == 0.0);
  // The same image big-endian (positive scale).
  const std::string big = std::string("Pf\n2 2\n1.0\n") +
                          std::string("\x3F\xC0\x00\x00\x40\x00\x00\x00", 8) +
                          std::string("\x3E\x80\x00\x00\x00\x00\x00\x00", 8);
  const DepthImage b = parseDepthImage(big, "hand.pfm", 0.001);
  CHECK(b.at(0, 1) == 1.5);
  CHECK(b.at(1, 1) == 2.0);
  CHECK(b.at(0, 0) == 0.25);
}
