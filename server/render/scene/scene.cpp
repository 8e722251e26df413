#include "render/scene/scene.h"

#include <algorithm>

namespace paprsek {

bool Scene::animated() const {
  return std::any_of(objects.begin(), objects.end(), [](const auto& o) { return o.motion; }) ||
         std::any_of(lights.begin(), lights.end(), [](const auto& l) { return l.motion; });
}

}  // namespace paprsek
