#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;
using Catch::Matchers::Contains;

namespace {
const char* const kGood = R"(name: test
sections:
  - {kappa: [-1, 2], length: [0.2, 0.4], radius: 0.03}
  - {kappa: [0, 5], length: [0.2, 0.4], radius: 0.02, kappa_rate: 2.0}
)";

std::string errorOf(const std::string& yaml) {
  try {
    parseArm(yaml, "arm.yaml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find('\n') == std::string::npos);
    return what;
  }
  FAIL("no error for: " << yaml);
  return {};
}
}  // namespace

TEST_CASE("the built-in OctArm carries the paper's printed ranges in SI") {
  const Arm arm = loadArm("octarm");
  REQUIRE(arm.sectionCount() == 3);
  CHECK(arm.section(0).kappa.min == -1.89);
  CHECK(arm.section(0).kappa.max == 2.28);
  CHECK(arm.section(1).kappa.min == 3.27);
  CHECK(arm.section(1).kappa.max == 3.79);
  CHECK(arm.section(2).kappa.min == -4.50);
  CHECK(arm.section(2).kappa.max == 8.08);
  CHECK(arm.section(0).length.min == 0.28);
  CHECK(arm.section(1).length.max == 0.44);
  CHECK(arm.section(2).length.max == 0.535);
  CHECK_FALSE(arm.isSpatial());
}

TEST_CASE("the shipped data/arms/octarm.yaml is the built-in arm") {
  std::ifstream in(std::string(CGRASP_SOURCE_DIR) + "/data/arms/octarm.yaml");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == builtinArmYaml("octarm"));
}

TEST_CASE("a good arm file parses with its optional keys") {
  const Arm arm = parseArm(kGood, "arm.yaml");
  CHECK(arm.name() == "test");
  CHECK(arm.section(1).kappa_rate == 2.0);
  // Keys left out take the documented defaults, so a minimal arm file drives every command.
  CHECK(arm.section(0).kappa_rate == kDefaultKappaRate);
  CHECK(arm.section(0).length_rate == kDefaultLengthRate);
  CHECK(arm.section(0).time_constant == kDefaultTimeConstant);
  CHECK(arm.section(0).dead_time == 0.0);
}

TEST_CASE("bad arm files are one-line errors naming file, key and value") {
  CHECK_THAT(errorOf("name: x\nsections: []\n"), Contains("arm.yaml") && Contains("sections"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [1, 0], length: [0.2, 0.4], radius: 0.03}\n"),
             Contains("sections[0].kappa") && Contains("greater"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, .nan], radius: 0.03}\n"),
             Contains("sections[0].length[1]") && Contains("finite"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: -0.03}\n"),
             Contains("sections[0].radius"));
  CHECK_THAT(
      errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03, colour: red}\n"),
      Contains("sections[0].colour") && Contains("unknown key"));
  CHECK_THAT(errorOf("name: x\nsection: []\n"), Contains("section") && Contains("unknown key"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [zero, 1], length: [0.2, 0.4], radius: 0.03}\n"),
             Contains("sections[0].kappa[0]") && Contains("zero"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: 1, length: [0.2, 0.4], radius: 0.03}\n"),
             Contains("[min, max]"));
  CHECK_THAT(errorOf("sections:\n  - {length: [0.2, 0.4], radius: 0.03}\n"),
             Contains("sections[0].kappa") && Contains("missing"));
  CHECK_THAT(errorOf("sections: [ {kappa: [0, 1]"), Contains("malformed YAML"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03,"
                     " coupled_limits: [[0, 0.2], [1, 0.2], [0.5, 0.4], [0.5, 0.3]]}\n"),
             Contains("coupled_limits") && Contains("convex"));
  // A key given twice: yaml-cpp keeps both and reads the first, so the second is an error.
  CHECK_THAT(errorOf("name: x\nname: y\nsections:\n  - {kappa: [0, 1], length: [0.2, 0.4], "
                     "radius: 0.03}\n"),
             Contains("name") && Contains("duplicate key") && Contains("line 2"));
  CHECK_THAT(errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03, "
                     "radius: 0.05}\n"),
             Contains("sections[0].radius") && Contains("duplicate key"));
  // Physical values the physics cannot model (MuJoCo stalls on them) are refused.
  for (const char* bad :
       {"bending_stiffness: 1e300", "bending_stiffness: 1e-9", "mass: 1e-12", "mass: 1e300"}) {
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    CHECK_THAT(errorOf("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03, " +
                       std::string(bad) + "}\n"),
               Contains("sections[0]." + key) && Contains("must be in"));
  }
  CHECK_NOTHROW(
      parseArm("sections:\n  - {kappa: [0, 1], length: [0.2, 0.4], radius: 0.03, "
               "bending_stiffness: 40, mass: 1.2}\n",
               "arm.yaml"));
}

TEST_CASE("input files are read whole, within a bound") {
  const std::string path = std::filesystem::temp_directory_path() / "cgrasp_bounded_read.txt";
  std::ofstream(path, std::ios::binary) << std::string(100, 'x') << '\0' << "tail";
  CHECK(readInputFile(path, "test file", 200) == std::string(100, 'x') + '\0' + "tail");
  CHECK_THROWS_WITH(readInputFile(path, "test file", 50),
                    Contains(path) && Contains("test file is larger than"));
  CHECK_THROWS_WITH(readInputFile(path + ".missing", "test file"),
                    Contains(".missing: cannot open test file"));
  std::filesystem::remove(path);
}

TEST_CASE("a missing arm file names the path") {
  CHECK_THROWS_WITH(loadArm("/nonexistent/arm.yaml"), Contains("/nonexistent/arm.yaml"));
}

TEST_CASE("coupled limits cut the corners of the box") {
  const Arm arm = parseArm(R"(sections:
  - kappa: [0, 4]
    length: [0.2, 0.4]
    radius: 0.03
    coupled_limits: [[0, 0.2], [4, 0.2], [4, 0.3], [2, 0.4], [0, 0.4]]
)",
                           "arm.yaml");
  CHECK(arm.section(0).admits(1.0, 0.39));
  CHECK(arm.section(0).admits(4.0, 0.3));
  CHECK_FALSE(arm.section(0).admits(3.9, 0.39));  // extreme curvature with extreme length
  CHECK_FALSE(arm.section(0).admits(-0.1, 0.3));
  Configuration q{{3.9}, {0.39}};
  CHECK_FALSE(arm.admits(q));
}

TEST_CASE("an arm says why it does not admit a configuration, exactly when it does not") {
  const Arm arm = parseArm(R"(sections:
  - {kappa: [-1, 2], length: [0.2, 0.4], radius: 0.03}
  - kappa: [0, 4]
    length: [0.2, 0.4]
    radius: 0.02
    coupled_limits: [[0, 0.2], [4, 0.2], [4, 0.3], [2, 0.4], [0, 0.4]]
)",
                           "arm.yaml");
  CHECK(arm.violation(Configuration({0.5, 1.0}, {0.3, 0.3})).empty());
  CHECK(arm.violation(Configuration({0.5, 9.0}, {0.3, 0.3})) ==
        "kappa[1] = 9 is outside the section's range [0, 4]");
  CHECK(arm.violation(Configuration({0.5, 1.0}, {0.1, 0.3})) ==
        "length[0] = 0.1 is outside the section's range [0.2, 0.4]");
  CHECK(arm.violation(Configuration({0.5, 3.9}, {0.3, 0.39})) ==
        "kappa[1], length[1] = (3.9, 0.39) are outside the section's coupled limits");
  CHECK_THAT(arm.violation(Configuration({std::nan(""), 1.0}, {0.3, 0.3})),
             Contains("kappa[0] = nan"));
  Configuration twisted({0.5, 1.0}, {0.3, 0.3});
  twisted.phi[0] = 0.1;  // a planar arm's sections have no twist range
  CHECK(arm.violation(twisted) == "phi[0] = 0.1 is outside the section's range [0, 0]");
  CHECK(arm.violation(Configuration({0.5}, {0.3})) == "has 1 sections, the arm 2");
  // Brute force over a grid reaching past every range: empty exactly when admitted.
  int outside = 0;
  for (double k0 = -1.5; k0 <= 2.5; k0 += 0.25) {
    for (double k1 = -0.5; k1 <= 4.5; k1 += 0.25) {
      for (double s1 = 0.15; s1 <= 0.45; s1 += 0.0125) {
        const Configuration q({k0, k1}, {0.3, s1});
        CHECK(arm.violation(q).empty() == arm.admits(q));
        outside += arm.admits(q) ? 0 : 1;
      }
    }
  }
  CHECK(outside > 100);
}
