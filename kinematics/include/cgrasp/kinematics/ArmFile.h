/// \file ArmFile.h
/// Reading arms: the built-in models and the YAML arm file of CONVENTIONS.md §3.
#pragma once

#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"

namespace cgrasp {

/// Names of the arms built into the library ("octarm").
std::vector<std::string> builtinArmNames();

/// A built-in arm by name, or a path to an arm file. Throws InputError.
Arm loadArm(const std::string& name_or_path);

/// Parses arm YAML text. `source` names the text in error messages (usually the path).
/// Unknown keys, wrong types, min > max, non-finite numbers, no sections and negative
/// radii are InputErrors of the form "<source>: <key>: <problem>".
Arm parseArm(const std::string& yaml_text, const std::string& source);

/// The YAML text of a built-in arm (what `data/arms/<name>.yaml` ships).
std::string builtinArmYaml(const std::string& name);

}  // namespace cgrasp
