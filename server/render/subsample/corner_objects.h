#pragma once
// Scene queries for a cell still mixed at the depth limit, traced "only
// against the objects seen at its corners" (thesis 3.2.1): nearest hits
// test those objects alone; shadow rays still ask the whole scene, since
// the occluder of a corner need not be seen from it.

#include <limits>
#include <vector>

#include "render/core/world.h"

namespace paprsek {

template <class Queries>
struct CornerObjects {
  const Queries& scene;
  const World& world;
  std::vector<uint32_t> objects;  // object ids, sorted

  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax, TraceCounters& c) const {
    std::optional<Hit> nearest;
    for (uint32_t id : objects)
      if (auto h = world.placedShape(id)->intersect(ray, tMin, tMax, c)) {
        tMax = h->t;
        nearest = h;
        nearest->object = id;
      }
    return nearest;
  }
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& c) const {
    return scene.occluded(ray, tMin, tMax, c);
  }
};

}  // namespace paprsek
