#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "HandPng.h"
#include "cgrasp/perception/ConvexHull.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/validity/Scene.h"
#include "support/CliRun.h"

using namespace cgrasp;

namespace {

using Run = cgrasp::test::CliResult;

Run run(const std::string& args) {
  return cgrasp::test::runCli(args);
}

std::string temp(const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)).string();
  cgrasp::test::removeAtExit(path);
  return path;
}

void requireOneLineError(const Run& r, const std::string& mention) {
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Contains(mention));
}

const std::string kData = std::string(CGRASP_SOURCE_DIR) + "/data";
const std::string kScene = kData + "/scenes/example.yaml";
const std::string kCamera = kData + "/cameras/kinect_overhead.yaml";

}  // namespace

TEST_CASE("render-depth then detect recovers the scene file's objects and writes a scene") {
  const std::string depth = temp("cgrasp_cli_depth.pgm"), rgb = temp("cgrasp_cli_rgb.ppm");
  const Run render = run("render-depth --scene " + kScene + " --camera " + kCamera + " --out " +
                         depth + " --rgb-out " + rgb + " --object-height can=0.15 --json");
  INFO(render.err);
  REQUIRE(render.code == 0);
  const auto rj = nlohmann::json::parse(render.out);
  CHECK(rj["width"] == 640);
  CHECK(rj["valid_pixels"] == 640 * 480);
  CHECK(rj["objects"][1]["height"] == 0.15);
  CHECK(rj["objects"][0]["height"] == 0.1);

  const std::string scene_out = temp("cgrasp_cli_detected.yaml");
  std::filesystem::remove(scene_out);
  const Run detect = run("detect --depth " + depth + " --camera " + kCamera + " --rgb " + rgb +
                         " --json --scene-out " + scene_out + " --target object_2 --wrap 0.5");
  INFO(detect.err);
  REQUIRE(detect.code == 0);
  const auto j = nlohmann::json::parse(detect.out);
  CHECK(j["table"]["found"] == true);
  REQUIRE(j["objects"].size() == 3);
  CHECK(j["objects"][0]["id"] == "object_1");
  CHECK(j["objects"][0]["height"].get<double>() == Approx(0.15).margin(0.002));
  CHECK(j["objects"][0]["color"].size() == 3);
  CHECK(j["timing"]["total"].get<double>() > 0.0);
  // The can (radius 5 cm) comes first; its enclosing circle matches within pixels.
  CHECK(j["objects"][0]["circle"]["radius"].get<double>() == Approx(0.05).margin(0.003));
  CHECK(j["objects"][0]["circle"]["center"][0].get<double>() == Approx(-0.35).margin(0.003));

  const Scene source = loadScene(kScene);
  const Scene scene = loadScene(scene_out);
  CHECK(scene.target == "object_2");
  CHECK(scene.wrap == 0.5);
  REQUIRE(scene.objects.size() == 3);
  // object_2 is the box of the source scene.
  CHECK(perception::hausdorffDistance(scene.objects[1].polygon, source.objects[0].polygon) < 0.005);

  // Default target: the nearest object.
  const Run nearest =
      run("detect --depth " + depth + " --camera " + kCamera + " --json --scene-out " + scene_out);
  REQUIRE(nearest.code == 0);
  CHECK(loadScene(scene_out).target == "object_1");

  // Text output names the objects.
  const Run text = run("detect --depth " + depth + " --camera " + kCamera);
  CHECK(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("3 objects") && Catch::Contains("object_3"));
}

TEST_CASE("detect exit codes: 1 without a solution, 2 with a one-line message for bad input") {
  const std::string depth = temp("cgrasp_cli_depth2.pgm");
  REQUIRE(run("render-depth --scene " + kScene + " --camera " + kCamera + " --out " + depth).code ==
          0);
  const std::string base = "detect --depth " + depth + " --camera " + kCamera;

  const Run unknown = run(base + " --json --scene-out " + temp("x.yaml") + " --target nope");
  CHECK(unknown.code == 1);
  CHECK_THAT(unknown.err, Catch::Contains("--target") && Catch::Contains("nope"));

  requireOneLineError(run("detect --depth /nonexistent.pgm --camera " + kCamera),
                      "/nonexistent.pgm");
  requireOneLineError(run("detect --depth " + depth + " --camera /nonexistent.yaml"),
                      "/nonexistent.yaml");
  const std::string bad_cam = temp("cgrasp_bad_camera.yaml");
  std::ofstream(bad_cam) << "width: 640\nheight: 480\nlens: fisheye\n";
  requireOneLineError(run("detect --depth " + depth + " --camera " + bad_cam), "lens: unknown key");
  const std::string bad_img = temp("cgrasp_bad_depth.pgm");
  std::ofstream(bad_img) << "P5\n640 480\n65535\n\x01\x02";
  requireOneLineError(run("detect --depth " + bad_img + " --camera " + kCamera),
                      "truncated pixel data");
  const std::string small = temp("cgrasp_small_depth.pgm");
  std::ofstream(small) << "P2\n2 1\n65535\n1200 1200\n";
  requireOneLineError(run("detect --depth " + small + " --camera " + kCamera), "2x1");
  requireOneLineError(run(base + " --min-height -0.01"), "--min-height");
  requireOneLineError(run(base + " --plane lidar"), "--plane");
  requireOneLineError(run(base + " --roi 1 0 0 1"), "--roi");
  requireOneLineError(run(base + " --scene-out " + temp("y.yaml") + " --arm /nonexistent_arm.yaml"),
                      "/nonexistent_arm.yaml");
  requireOneLineError(run(base + " --scene-out " + temp("y.yaml") + " --start-kappa 0 3.5 0"),
                      "--start-kappa");
  requireOneLineError(run(base + " --target object_1"), "--scene-out");

  // An empty view is not bad input: no table, exit 1, the JSON still reports it.
  const std::string empty = temp("cgrasp_empty_depth.pgm");
  {
    std::ofstream out(empty, std::ios::binary);
    out << "P5\n640 480\n65535\n" << std::string(640 * 480 * 2, '\0');
  }
  const Run none = run("detect --json --depth " + empty + " --camera " + kCamera);
  CHECK(none.code == 1);
  CHECK(nlohmann::json::parse(none.out)["table"]["found"] == false);
  CHECK_THAT(none.err, Catch::Contains("no table plane"));
}

TEST_CASE("render-depth rejects bad input with one line") {
  const std::string out = temp("cgrasp_cli_depth3.pgm");
  const std::string base =
      "render-depth --scene " + kScene + " --camera " + kCamera + " --out " + out;
  requireOneLineError(run(base + " --object-height mug=0.1"), "mug");
  requireOneLineError(run(base + " --object-height can=tall"), "can=tall");
  requireOneLineError(run(base + " --height 0"), "--height");
  requireOneLineError(run(base + " --dropout 2"), "--dropout");
  requireOneLineError(
      run("render-depth --scene /nonexistent.yaml --camera " + kCamera + " --out " + out),
      "/nonexistent.yaml");
  // A .pfm name writes float metres.
  const std::string pfm = temp("cgrasp_cli_depth.pfm");
  REQUIRE(run("render-depth --scene " + kScene + " --camera " + kCamera + " --out " + pfm).code ==
          0);
  const Run detect = run("detect --json --depth " + pfm + " --camera " + kCamera);
  REQUIRE(detect.code == 0);
  CHECK(nlohmann::json::parse(detect.out)["objects"].size() == 3);
}

TEST_CASE("detect reads 16-bit PNG depth and writes an overlay; bad PNG and camera files exit 2") {
  const std::string depth = temp("cgrasp_cli_depth.png");
  const std::string rgb = temp("cgrasp_cli_rgb.png");
  REQUIRE(run("render-depth --scene " + kScene + " --camera " + kCamera + " --out " + depth +
              " --rgb-out " + temp("cgrasp_cli_rgb.ppm"))
              .code == 0);
  perception::writePng(rgb, perception::readColorImage(temp("cgrasp_cli_rgb.ppm")));
  const std::string overlay = temp("cgrasp_cli_overlay.png");
  const Run ok = run("detect --json --depth " + depth + " --camera " + kCamera + " --rgb " + rgb +
                     " --overlay " + overlay);
  REQUIRE(ok.code == 0);
  const auto j = nlohmann::json::parse(ok.out);
  CHECK(j["objects"].size() == 3);
  CHECK(j["objects"][0]["truncated"] == false);
  CHECK(j["objects"][0].contains("color"));
  CHECK(j["timing"]["total"].get<double>() > 0.0);
  CHECK(j["overlay"] == overlay);
  const perception::RgbImage picture = perception::readColorImage(overlay);
  CHECK(picture.width == 640);
  CHECK(picture.height == 480);
  // The outlines are drawn white over the dimmed false colour.
  size_t white = 0;
  for (const auto& p : picture.pixels) white += (p[0] == 255 && p[1] == 255 && p[2] == 255);
  CHECK(white > 500);

  const std::string truncated = temp("cgrasp_cut.png");
  {
    const std::string bytes =
        cgrasp::test::handPng(640, 480, 1, 16, std::vector<std::uint16_t>(640 * 480, 1200));
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  requireOneLineError(run("detect --depth " + truncated + " --camera " + kCamera),
                      "cgrasp_cut.png");
  const std::string eight = temp("cgrasp_8bit.png");
  std::ofstream(eight, std::ios::binary)
      << cgrasp::test::handPng(640, 480, 1, 8, std::vector<std::uint16_t>(640 * 480, 120));
  requireOneLineError(run("detect --depth " + eight + " --camera " + kCamera), "8-bit PNG");
  const std::string small = temp("cgrasp_small.png");
  std::ofstream(small, std::ios::binary)
      << cgrasp::test::handPng(320, 240, 1, 16, std::vector<std::uint16_t>(320 * 240, 1200));
  requireOneLineError(run("detect --depth " + small + " --camera " + kCamera), "320x240");
  const std::string info = temp("cgrasp_nan_info.yaml");
  std::ofstream(info) << "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, "
                         "data: [.nan, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}\n";
  const std::string cam = temp("cgrasp_info_cam.yaml");
  std::ofstream(cam) << "intrinsics_file: " << info
                     << "\nextrinsics: {translation: [0, 1.2, 0.7], rotation: [[1, 0, 0], "
                        "[0, 0, -1], [0, 1, 0]]}\n";
  requireOneLineError(run("detect --depth " + depth + " --camera " + cam), "camera_matrix.data[0]");
  const std::string unknown = temp("cgrasp_unknown_cam.yaml");
  std::ofstream(unknown) << "intrinsics_file: " << info << "\nlens: fisheye\n";
  requireOneLineError(run("detect --depth " + depth + " --camera " + unknown), "lens: unknown key");
  requireOneLineError(
      run("detect --depth " + depth + " --camera " + kCamera + " --overlay /nonexistent/dir/o.png"),
      "/nonexistent/dir/o.png");
}
