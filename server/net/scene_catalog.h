#pragma once
// The scenes clients may switch between, loaded once at start-up and
// shared (immutable) by every session.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "net/scene_assets.h"
#include "render/scene/scene.h"

namespace paprsek::net {

struct CatalogScene {
  std::string name;
  std::filesystem::path path;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<SceneAssets> assets = std::make_shared<SceneAssets>();  // grid mode textures
  bool animated = false;  // scene->animated(), which visits every object, asked once
};

class SceneCatalog {
 public:
  /// Loads every *.json in `dir` (ones that fail are skipped, with a
  /// warning) and `initial`: a scene file, or the name of one in `dir`.
  /// Thesis scenes come first in thesis order (spheres, mirrors, textured),
  /// then the rest by name. Throws std::runtime_error when `initial`
  /// cannot be found or loaded.
  static SceneCatalog load(const std::filesystem::path& dir, const std::string& initial);

  size_t size() const { return scenes_.size(); }
  const CatalogScene& at(size_t index) const { return scenes_.at(index); }
  size_t initialIndex() const { return initial_; }
  /// Scenes that could not be loaded, one line each.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::vector<CatalogScene> scenes_;
  size_t initial_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace paprsek::net
