#pragma once
// FastScene behind the scalar tracer's query interface (tracer_impl.h), for
// the single-ray paths: incoherent rays and the adaptive grid's samples.

#include <optional>

#include "render/fast/fast_scene.h"

namespace paprsek {

struct FastQueries {
  const FastScene& scene;
  const PrimaryFrame* primary = nullptr;  // for the packet paths' primary rays

  std::optional<Hit> intersect(const Ray& r, float tMin, float tMax, TraceCounters& c) const {
    PrimHit h;
    h.t = tMax;
    if (!scene.intersect(r, tMin, h, c)) return std::nullopt;
    return scene.surface(r, h, tMin);
  }
  bool occluded(const Ray& r, float tMin, float tMax, TraceCounters& c) const {
    return scene.occluded(r, tMin, tMax, c);
  }
};

}  // namespace paprsek
