#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/Scene.h"
#include "support/TempFiles.h"

using namespace cgrasp;

namespace {

const std::string kBase = R"(arm: octarm
start: {kappa: [0.0, 3.5, 0.0], length: [0.30, 0.30, 0.40]}
wrap: 0.5
squeeze: 0.0
target: box
objects:
  - {id: box,   polygon: [[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]}
  - {id: can,   circle: {center: [-0.3, 0.6], radius: 0.05}}
  - {id: crate, box: {center: [0.1, 1.0], size: [0.2, 0.1], yaw: 0.3}}
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// The message must be one line naming the file and every fragment given.
void requireError(const std::string& yaml, std::vector<std::string> fragments) {
  try {
    parseScene(yaml, "bad.yaml", ".");
    FAIL("no error for:\n" << yaml);
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    REQUIRE(m.find('\n') == std::string::npos);
    REQUIRE(m.rfind("bad.yaml: ", 0) == 0);
    for (const auto& f : fragments) REQUIRE(m.find(f) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the example scene and the §6 text load with every key") {
  const Scene s = loadScene(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/example.yaml");
  REQUIRE(s.arm.name() == "octarm");
  REQUIRE(s.objects.size() == 3);
  REQUIRE(s.target == "box");
  REQUIRE(s.targetObject().kind == SceneObject::Kind::Polygon);
  REQUIRE(s.wrap == 0.5);
  REQUIRE(s.squeeze == 0.0);
  REQUIRE(s.start.kappa[1] == 3.5);
  REQUIRE(s.start.length[2] == 0.40);
  REQUIRE(s.objects[1].kind == SceneObject::Kind::Circle);
  REQUIRE(s.objects[1].radius == 0.05);
  REQUIRE(s.objects[2].kind == SceneObject::Kind::Box);
  REQUIRE(s.objects[2].yaw == 0.3);
  REQUIRE(s.objects[2].size.x() == 0.2);
  REQUIRE(ExactPlanarChecker(s).isValid(s.start));
  // Outlines come back counter-clockwise whatever the file's winding.
  const auto cw = SceneObject::makePolygon("p", {{0, 0}, {0, 1}, {1, 0}}).outline();
  REQUIRE(cw[0].x() * cw[1].y() - cw[1].x() * cw[0].y() + cw[1].x() * cw[2].y() -
              cw[2].x() * cw[1].y() + cw[2].x() * cw[0].y() - cw[0].x() * cw[2].y() >
          0.0);
  // Box corners follow the right-handed yaw about +y: local x is (cos, -sin).
  // The long axis's +x end must come out at (cos 0.5, -sin 0.5): the opposite sign of yaw
  // would put it at (cos 0.5, +sin 0.5), so z tells the two apart.
  const auto corners = SceneObject::makeBox("b", {0, 0}, {2.0, 0.0001}, 0.5).outline();
  Eigen::Vector2d far_end(-1e9, 0.0);
  for (const auto& c : corners)
    if (c.x() > far_end.x()) far_end = c;
  REQUIRE(far_end.x() == Approx(std::cos(0.5)).margin(1e-3));
  REQUIRE(far_end.y() == Approx(-std::sin(0.5)).margin(1e-3));
}

TEST_CASE("the physical keys of §10 default, parse, round-trip and are validated") {
  const Scene plain = parseScene(kBase, "plain.yaml", ".");
  REQUIRE(plain.table_friction == 0.5);
  REQUIRE(plain.objects[0].height == 0.1);
  REQUIRE(plain.objects[0].mass == 0.3);
  REQUIRE(plain.objects[0].friction == 0.8);
  const std::string physical =
      replaced("{id: can,", "{id: can, height: 0.12, mass: 0.4, friction: 0.6,") +
      "table_friction: 0.3\n";
  const Scene s = parseScene(physical, "physical.yaml", ".");
  REQUIRE(s.table_friction == 0.3);
  REQUIRE(s.objects[1].height == 0.12);
  REQUIRE(s.objects[1].mass == 0.4);
  REQUIRE(s.objects[1].friction == 0.6);
  REQUIRE(s.objects[0].mass == 0.3);
  const Scene back = parseScene(sceneToYaml(s, "octarm"), "back.yaml", ".");
  REQUIRE(back.table_friction == 0.3);
  REQUIRE(back.objects[1].height == 0.12);
  REQUIRE(back.objects[1].mass == 0.4);
  REQUIRE(back.objects[1].friction == 0.6);
  REQUIRE(back.objects[2].friction == 0.8);
  // Defaults are not written: a planning scene stays as short as §6 shows it.
  REQUIRE(sceneToYaml(plain, "octarm").find("friction") == std::string::npos);
  requireError(replaced("{id: can,", "{id: can, mass: 0,"), {"objects[1].mass", "[0.001, 1000]"});
  // Beyond what the physics can model: MuJoCo stalled (1e-12 kg), printed a Qhull dump
  // (1e-9 m) or flooded its output with warnings (friction 1e300) on these.
  requireError(replaced("{id: can,", "{id: can, mass: 1e-12,"), {"objects[1].mass", "1e-12"});
  requireError(replaced("{id: can,", "{id: can, height: 1e-9,"), {"objects[1].height", "1e-09"});
  requireError(replaced("{id: can,", "{id: can, height: 1e300,"), {"objects[1].height"});
  requireError(replaced("{id: can,", "{id: can, friction: 1e300,"),
               {"objects[1].friction", "[0, 10]"});
  requireError(kBase + "table_friction: 1e300\n", {"table_friction", "[0, 10]"});
  requireError(replaced("{id: can,", "{id: can, height: -0.1,"), {"objects[1].height"});
  requireError(replaced("{id: can,", "{id: can, friction: -1,"), {"objects[1].friction"});
  requireError(replaced("{id: can,", "{id: can, friction: .nan,"), {"objects[1].friction"});
  requireError(kBase + "table_friction: -0.2\n", {"table_friction", "-0.2"});
  requireError(kBase + "table_friction: [1]\n", {"table_friction"});
}

TEST_CASE("an arm path is relative to the scene file") {
  const auto dir = std::filesystem::temp_directory_path() / "cgrasp_scene_test";
  std::filesystem::create_directories(dir / "arms");
  cgrasp::test::removeAtExit(dir.string());
  std::filesystem::copy_file(std::string(CGRASP_SOURCE_DIR) + "/data/arms/octarm.yaml",
                             dir / "arms" / "mine.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream out(dir / "scene.yaml");
    out << replaced("arm: octarm", "arm: arms/mine.yaml");
  }
  REQUIRE(loadScene((dir / "scene.yaml").string()).arm.sectionCount() == 3);
  {
    std::ofstream out(dir / "scene.yaml");
    out << replaced("arm: octarm", "arm: arms/missing.yaml");
  }
  REQUIRE_THROWS_WITH(loadScene((dir / "scene.yaml").string()),
                      Catch::Contains("arm: ") && Catch::Contains("missing.yaml"));
  REQUIRE_THROWS_WITH(loadScene((dir / "none.yaml").string()),
                      Catch::Contains("none.yaml: cannot open"));
}

TEST_CASE("bad scene files are one-line errors naming the file, key and value") {
  SECTION("malformed YAML") {
    requireError("arm: [octarm\nstart: {", {"malformed YAML"});
  }
  SECTION("unknown key") {
    requireError(kBase + "colour: red\n", {"colour", "unknown key"});
  }
  SECTION("unknown key in an object") {
    requireError(replaced("{id: can,", "{id: can, colour: red,"),
                 {"objects[1].colour", "unknown key"});
  }
  SECTION("unknown key in a circle") {
    requireError(replaced("radius: 0.05}", "radius: 0.05, r: 1}"), {"objects[1].circle.r"});
  }
  SECTION("duplicate key") {
    // yaml-cpp keeps both and lookups read the first: the second wrap would be ignored.
    requireError(kBase + "wrap: 0.9\n", {"wrap", "duplicate key"});
  }
  SECTION("a second YAML document") {
    // yaml-cpp's Load reads the first document only: the second's wrap would be ignored.
    requireError(kBase + "---\nwrap: 0.9\n", {"second YAML document"});
    requireError(kBase + "...\nwrap: 0.9\n", {"second YAML document"});
    CHECK_NOTHROW(parseScene("---\n" + kBase, "marked.yaml", "."));
  }
  SECTION("duplicate key in an object") {
    requireError(replaced("{id: can,", "{id: can, mass: 0.2, mass: 0.4,"),
                 {"objects[1].mass", "duplicate key"});
  }
  SECTION("unknown target id") {
    requireError(replaced("target: box", "target: cup"), {"target", "'cup'"});
  }
  SECTION("duplicate id") {
    requireError(replaced("{id: crate,", "{id: can,"), {"objects[2].id", "duplicate", "'can'"});
  }
  SECTION("polygon with fewer than 3 points") {
    requireError(
        replaced("[[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]", "[[0.40, 0.55], [0.62, 0.58]]"),
        {"objects[0].polygon", "at least 3"});
  }
  SECTION("a polygon too small to be an object") {
    // Its extent is tiny too, so the relative zero-area test alone let it through.
    requireError(replaced("[[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]",
                          "[[0.0, 0.5], [1e-12, 0.5], [0.0, 0.500000000001]]"),
                 {"objects[0].polygon", "degenerate"});
  }
  SECTION("self-intersecting polygon") {
    requireError(replaced("[[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]",
                          "[[0.4, 0.5], [0.6, 0.7], [0.6, 0.5], [0.4, 0.7]]"),
                 {"objects[0].polygon", "self-intersecting"});
  }
  SECTION("zero-area polygon") {
    requireError(replaced("[[0.40, 0.55], [0.62, 0.58], [0.55, 0.80]]",
                          "[[0.4, 0.5], [0.5, 0.6], [0.6, 0.7]]"),
                 {"objects[0].polygon"});
  }
  SECTION("NaN") {
    requireError(replaced("radius: 0.05", "radius: .nan"), {"objects[1].circle.radius", "finite"});
  }
  SECTION("not a number") {
    requireError(replaced("radius: 0.05", "radius: big"), {"objects[1].circle.radius", "'big'"});
  }
  SECTION("negative radius") {
    requireError(replaced("radius: 0.05", "radius: -0.05"), {"objects[1].circle.radius", "-0.05"});
  }
  SECTION("negative size") {
    requireError(replaced("size: [0.2, 0.1]", "size: [0.2, -0.1]"),
                 {"objects[2].box.size", "-0.1"});
  }
  SECTION("two shapes in one object") {
    requireError(replaced("{id: can,", "{id: can, polygon: [[0,0],[1,0],[0,1]],"),
                 {"objects[1]", "exactly one"});
  }
  SECTION("wrap outside (0, 2]") {
    requireError(replaced("wrap: 0.5", "wrap: 2.5"), {"wrap", "2.5"});
    requireError(replaced("wrap: 0.5", "wrap: 0"), {"wrap", "(0, 2]"});
  }
  SECTION("negative squeeze") {
    requireError(replaced("squeeze: 0.0", "squeeze: -0.01"), {"squeeze", "-0.01"});
  }
  SECTION("a number written as a quoted string") {
    // YAML reads "0.5" as text; yaml-cpp converted it silently.
    requireError(replaced("wrap: 0.5", "wrap: \"0.5\""), {"wrap", "quoted string"});
    requireError(replaced("kappa: [0.0, 3.5, 0.0]", "kappa: [0.0, '3.5', 0.0]"),
                 {"start.kappa", "quoted string \"3.5\""});
  }
  SECTION("squeeze through the whole tube") {
    requireError(replaced("squeeze: 0.0", "squeeze: 0.03"), {"squeeze", "0.03"});
  }
  SECTION("start outside the limits") {
    requireError(replaced("kappa: [0.0, 3.5, 0.0]", "kappa: [0.0, 0.0, 0.0]"),
                 {"start.kappa[1]", "0", "[3.27, 3.79]"});
    requireError(replaced("0.30, 0.30, 0.40]", "0.30, 0.30, 0.90]"), {"start.length[2]", "0.9"});
  }
  SECTION("start with the wrong count") {
    requireError(replaced("kappa: [0.0, 3.5, 0.0]", "kappa: [0.0, 3.5]"),
                 {"start.kappa", "expected 3", "got 2"});
  }
  SECTION("missing keys") {
    requireError(replaced("target: box\n", ""), {"target", "missing"});
    requireError("arm: octarm\ntarget: a\nobjects: []\n", {"start", "missing"});
  }
  SECTION("unknown arm") {
    requireError(replaced("arm: octarm", "arm: noodle"), {"arm", "noodle"});
  }
}

TEST_CASE("scenes built in code are validated the same way") {
  Scene s(loadArm("octarm"));
  s.source = "generated";
  s.objects.push_back(SceneObject::makeCircle("a", {0.5, 0.5}, 0.1));
  s.target = "a";
  REQUIRE_NOTHROW(validateScene(s));
  s.objects.push_back(SceneObject::makeCircle("a", {0.5, 0.5}, 0.1));
  REQUIRE_THROWS_WITH(validateScene(s), Catch::StartsWith("generated: objects[1].id"));
  s.objects.pop_back();
  s.objects.push_back(SceneObject::makePolygon("p", {{0, 0}, {1, 0}}));
  REQUIRE_THROWS_WITH(validateScene(s), Catch::Contains("at least 3"));
  s.objects.pop_back();
  s.target = "zzz";
  REQUIRE_THROWS_AS(validateScene(s), InputError);
  REQUIRE_THROWS_AS(s.targetObject(), InputError);
  REQUIRE_THROWS_AS(ExactPlanarChecker(s), InputError);
}
