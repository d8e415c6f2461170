#include "cgrasp/kinematics/ArmFile.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/YamlReader.h"

namespace cgrasp {

namespace {

// The paper's printed OctArm ranges (Sec. VI) in SI. The paper gives no tube radii and
// no rates: 45, 35 and 25 mm radii are assumptions read off the tapering OctArm in its
// photographs; the rates are assumptions that reproduce its slow open-loop execution
// (tens of seconds per grasp, Table II).
const char* const kOctArmYaml = R"(name: octarm
sections:            # base first; paper, Sec. VI, converted from cm to m
  - kappa: [-1.89, 2.28]     # 1/m
    length: [0.28, 0.42]     # m
    radius: 0.045            # m, assumed (not in the paper)
    kappa_rate: 0.5          # 1/(m s), assumed: a slow open-loop pneumatic arm
    length_rate: 0.02        # m/s, assumed
    bending_stiffness: 40    # N m^2, assumed (physics): stiffest at the base
    mass: 0.6                # kg, assumed (physics)
  - kappa: [3.27, 3.79]
    length: [0.265, 0.44]
    radius: 0.035
    kappa_rate: 0.5
    length_rate: 0.02
    bending_stiffness: 20
    mass: 0.4
  - kappa: [-4.50, 8.08]
    length: [0.325, 0.535]
    radius: 0.025
    kappa_rate: 1.0
    length_rate: 0.02
    bending_stiffness: 10
    mass: 0.25
)";

class ArmParser : private detail::YamlReader {
 public:
  using YamlReader::guarded;
  explicit ArmParser(std::string source) : YamlReader(std::move(source)) {}

  Arm parse(const std::string& text) {
    const YAML::Node root = load(text);
    if (!root.IsMap()) fail("", "expected a mapping with 'name' and 'sections'");
    checkKeys(root, "", {"name", "sections"});
    std::string name = "arm";
    if (root["name"]) name = scalar(root["name"], "name");
    const YAML::Node sections = root["sections"];
    if (!sections) fail("sections", "missing");
    if (!sections.IsSequence()) fail("sections", "expected a list of sections");
    if (sections.size() == 0) fail("sections", "no sections");
    std::vector<SectionSpec> specs;
    for (size_t i = 0; i < sections.size(); ++i) {
      specs.push_back(section(sections[i], "sections[" + std::to_string(i) + "]"));
    }
    try {
      return Arm(name, std::move(specs));
    } catch (const InputError& e) {
      throw InputError(source() + ": " + e.what());
    }
  }

 private:
  Range range(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(key, "expected [min, max]");
    Range r{number(node[0], key + "[0]"), number(node[1], key + "[1]")};
    if (r.min > r.max) {
      std::ostringstream os;
      os << "min " << r.min << " is greater than max " << r.max;
      fail(key, os.str());
    }
    return r;
  }

  SectionSpec section(const YAML::Node& node, const std::string& where) {
    if (!node.IsMap()) fail(where, "expected a mapping");
    checkKeys(node, where,
              {"kappa", "length", "radius", "phi", "kappa_rate", "length_rate", "phi_rate",
               "time_constant", "dead_time", "bending_stiffness", "mass", "coupled_limits"});
    SectionSpec spec;
    for (const char* required : {"kappa", "length", "radius"}) {
      if (!node[required]) fail(where + "." + required, "missing");
    }
    spec.kappa = range(node["kappa"], where + ".kappa");
    spec.length = range(node["length"], where + ".length");
    if (spec.length.min <= 0.0) fail(where + ".length", "min must be positive");
    spec.radius = number(node["radius"], where + ".radius");
    if (spec.radius < 0.0) fail(where + ".radius", "must not be negative");
    if (node["phi"]) spec.phi = range(node["phi"], where + ".phi");
    // An optional number kept to [lo, hi]. Actuation rates this slow are unit mistakes (a
    // path would take years to follow); physical values this far out make MuJoCo's
    // integration stall or blow up rather than model any arm.
    auto bounded = [&](const char* key, double& out, double lo, double hi, const char* unit) {
      if (!node[key]) return;
      out = number(node[key], where + "." + key);
      if (!(out >= lo && out <= hi)) {
        std::ostringstream message;
        message << "must be in [" << lo << ", " << hi << "] " << unit << ", got " << out;
        fail(where + "." + key, message.str());
      }
    };
    bounded("kappa_rate", spec.kappa_rate, 1e-6, 1e6, "1/(m s)");
    bounded("length_rate", spec.length_rate, 1e-6, 1e6, "m/s");
    bounded("phi_rate", spec.phi_rate, 1e-6, 1e6, "rad/s");
    auto delay = [&](const char* key, double& out) {
      if (!node[key]) return;
      out = number(node[key], where + "." + key);
      if (out < 0.0) fail(where + "." + key, "must not be negative");
    };
    delay("time_constant", spec.time_constant);
    delay("dead_time", spec.dead_time);
    bounded("bending_stiffness", spec.bending_stiffness, 1e-3, 1e6, "N m^2");
    bounded("mass", spec.mass, 1e-3, 1e3, "kg");
    if (const YAML::Node poly = node["coupled_limits"]) {
      const std::string key = where + ".coupled_limits";
      if (!poly.IsSequence()) fail(key, "expected a list of [kappa, length] vertices");
      for (size_t i = 0; i < poly.size(); ++i) {
        const std::string vk = key + "[" + std::to_string(i) + "]";
        if (!poly[i].IsSequence() || poly[i].size() != 2) fail(vk, "expected [kappa, length]");
        spec.coupled_limits.emplace_back(number(poly[i][0], vk + "[0]"),
                                         number(poly[i][1], vk + "[1]"));
      }
    }
    return spec;
  }
};

}  // namespace

std::vector<std::string> builtinArmNames() {
  return {"octarm"};
}

std::string builtinArmYaml(const std::string& name) {
  if (name == "octarm") return kOctArmYaml;
  throw InputError("unknown built-in arm '" + name + "' (built-in: octarm)");
}

Arm parseArm(const std::string& yaml_text, const std::string& source) {
  ArmParser parser(source);
  return parser.guarded([&] { return parser.parse(yaml_text); });
}

Arm loadArm(const std::string& name_or_path) {
  for (const auto& name : builtinArmNames()) {
    if (name == name_or_path) return parseArm(builtinArmYaml(name), name);
  }
  return parseArm(readInputFile(name_or_path, "arm file (built-in arms: octarm)"), name_or_path);
}

}  // namespace cgrasp
