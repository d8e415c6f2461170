/// \file SceneWriter.h
/// Writes a scene as the YAML of CONVENTIONS.md §6, so detected objects can be handed to
/// `cgrasp plan`. Numbers are written to the micrometre, far below sensing accuracy, so the
/// file stays readable and reads back as the same scene.
#pragma once

#include <string>

#include "cgrasp/validity/Scene.h"

namespace cgrasp::perception {

/// The scene as YAML text. `arm_ref` is what the `arm:` key says: a built-in name or a path
/// (relative paths are read relative to the scene file). `comment`, if not empty, is written
/// as a leading comment line.
std::string sceneToYaml(const Scene& scene, const std::string& arm_ref,
                        const std::string& comment = "");

/// Writes sceneToYaml to `path`. Throws InputError when the file cannot be written.
void writeSceneFile(const std::string& path, const Scene& scene, const std::string& arm_ref,
                    const std::string& comment = "");

}  // namespace cgrasp::perception
