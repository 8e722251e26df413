#pragma once
// The fast tracer (thesis 3.1): the reference algorithm on the compiled
// scene, tracing SIMD packets of neighbouring pixels (or single rays).

#include "render/core/frame.h"
#include "render/core/tile.h"
#include "render/fast/fast_scene.h"
#include "render/fast/primary_frame.h"

namespace paprsek {

/// Renders tiles of one frame. Cheap to make; holds no per-frame memory.
class FastTracer {
 public:
  /// `primary`: the frame's primary-ray terms, prepared for request's
  /// camera and traced size (null: none).
  FastTracer(const FastScene& scene, const World& world, const FrameRequest& request,
             const PrimaryFrame* primary = nullptr)
      : scene_(scene), world_(world), request_(request), primary_(primary) {}

  void renderTile(const TileRect& tile, Image8& image, TraceCounters& counters) const;

 private:
  template <int N>
  void renderPackets(const TileRect& tile, Image8& image, TraceCounters& counters) const;
  void renderSingleRays(const TileRect& tile, Image8& image, TraceCounters& counters) const;

  const FastScene& scene_;
  const World& world_;
  const FrameRequest& request_;
  const PrimaryFrame* primary_;
};

}  // namespace paprsek
