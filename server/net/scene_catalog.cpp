#include "net/scene_catalog.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include "protocol/limits.h"
#include "render/scene/scene_loader.h"

namespace paprsek::net {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 3> kThesisOrder{"spheres", "mirrors", "textured"};

size_t orderRank(const fs::path& path) {
  auto it = std::find(kThesisOrder.begin(), kThesisOrder.end(), path.stem().string());
  return size_t(it - kThesisOrder.begin());
}

std::vector<fs::path> sceneFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(fs::weakly_canonical(entry.path()));
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return std::pair(orderRank(a), a.filename()) < std::pair(orderRank(b), b.filename());
  });
  return files;
}

CatalogScene loadOne(const fs::path& path) {
  auto scene = std::make_shared<const Scene>(loadScene(path));
  std::string name = scene->name.empty() ? path.stem().string() : scene->name;
  CatalogScene loaded{name.substr(0, proto::kMaxNameLength), path, std::move(scene)};
  loaded.animated = loaded.scene->animated();
  return loaded;
}

/// `initial` as a path: an existing file, else `dir`/NAME.json.
fs::path initialPath(const fs::path& dir, const std::string& initial) {
  if (fs::is_regular_file(initial)) return fs::weakly_canonical(initial);
  fs::path named = dir / (initial + ".json");
  if (fs::is_regular_file(named)) return fs::weakly_canonical(named);
  throw std::runtime_error("--scene: '" + initial + "' is neither a file nor a scene in " +
                           dir.string());
}

}  // namespace

SceneCatalog SceneCatalog::load(const fs::path& dir, const std::string& initial) {
  SceneCatalog catalog;
  fs::path first = initialPath(dir, initial);
  for (const fs::path& file : sceneFiles(dir)) {
    if (catalog.scenes_.size() == proto::kMaxScenes) break;
    if (file == first) catalog.initial_ = catalog.scenes_.size();
    try {
      catalog.scenes_.push_back(loadOne(file));
    } catch (const std::exception& e) {
      if (file == first) throw;
      catalog.warnings_.push_back(e.what());
    }
  }
  bool listed = std::any_of(catalog.scenes_.begin(), catalog.scenes_.end(),
                            [&](const CatalogScene& s) { return s.path == first; });
  if (!listed) {  // a file outside the folder: first in the list
    catalog.scenes_.insert(catalog.scenes_.begin(), loadOne(first));
    if (catalog.scenes_.size() > proto::kMaxScenes) catalog.scenes_.pop_back();
    catalog.initial_ = 0;
  }
  return catalog;
}

}  // namespace paprsek::net
