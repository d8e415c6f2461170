/// \file ConfigurationFile.h
/// Lists of configurations in JSON, as `cgrasp check --configs` and `cgrasp execute --path`
/// read them: [{"kappa": [...], "length": [...]}, ...] ("phi" too for a spatial arm), or
/// the output of `cgrasp plan --json`, whose "path" is such a list.
#pragma once

#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Parses JSON text; `source` names it in errors. One value per section of `arm` is
/// required for each key; values must be finite (ranges are not checked here). Throws a
/// one-line InputError naming the source and the entry.
std::vector<Configuration> parseConfigurations(const std::string& text, const std::string& source,
                                               const Arm& arm);
/// The same from a file.
std::vector<Configuration> readConfigurations(const std::string& path, const Arm& arm);

}  // namespace cgrasp
