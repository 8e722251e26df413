#pragma once
// Readers for values that several parts of a scene file share: colours,
// transforms, motions and references to named definitions.

#include <exception>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/math/transform.h"
#include "render/scene/json_reader.h"
#include "render/scene/motion.h"
#include "render/scene/scene_loader.h"

namespace paprsek {

/// A colour of a surface: 3 numbers in [0, 1].
Color readSurfaceColor(const JsonValue& v);
/// A colour of light: 3 numbers >= 0.
Color readLightColor(const JsonValue& v);
/// An array of transform steps, composed first step first.
Transform readTransform(const JsonValue& v);
Motion readMotion(const JsonValue& v);

/// Names defined in a section (textures, materials), in file order.
class NameTable {
 public:
  explicit NameTable(std::string kind) : kind_(std::move(kind)) {}
  void add(const std::string& name);
  /// The index of the name `ref` holds; fails with
  /// `unknown <kind> "x" (defined: a, b)` when there is none.
  size_t lookup(const JsonValue& ref) const;

 private:
  std::string kind_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, size_t> index_;
};

/// Runs `make`, turning any exception but SceneError into one at `at`.
template <typename F>
auto guarded(const JsonValue& at, F make) -> decltype(make()) {
  try {
    return make();
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    at.fail(e.what());
  }
}

}  // namespace paprsek
