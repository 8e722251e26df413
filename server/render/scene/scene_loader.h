#pragma once
// JSON scene files (format: docs/SCENES.md).

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "render/scene/scene.h"

namespace paprsek {

/// A scene file that cannot be loaded. The message names the file, the JSON
/// path of the field and what was expected, e.g.
/// "scenes/x.json: /objects/3/radius: expected a positive number, got -1".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a scene file; textures and meshes are found relative to it.
Scene loadScene(const std::filesystem::path& path);

/// Parses scene JSON text. `sourceName` prefixes messages; relative asset
/// paths resolve against `baseDir`.
Scene parseScene(std::string_view json, const std::string& sourceName,
                 const std::filesystem::path& baseDir);

}  // namespace paprsek
