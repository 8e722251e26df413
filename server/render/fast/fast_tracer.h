#pragma once
// The fast tracer (thesis 3.1): the reference algorithm on the compiled
// scene, tracing SIMD packets of neighbouring pixels (or single rays).

#include "render/core/frame.h"
#include "render/core/tile.h"
#include "render/fast/fast_scene.h"

namespace paprsek {

/// Renders tiles of one frame. Cheap to make; holds no per-frame memory.
class FastTracer {
 public:
  FastTracer(const FastScene& scene, const World& world, const FrameRequest& request)
      : scene_(scene), world_(world), request_(request) {}

  void renderTile(const TileRect& tile, Image8& image, TraceCounters& counters) const;

 private:
  template <int N>
  void renderPackets(const TileRect& tile, Image8& image, TraceCounters& counters) const;
  void renderSingleRays(const TileRect& tile, Image8& image, TraceCounters& counters) const;

  const FastScene& scene_;
  const World& world_;
  const FrameRequest& request_;
};

}  // namespace paprsek
