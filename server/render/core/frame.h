#pragma once
// What one frame asks for and what it reports: the renderer's entry point
// (renderer.h) takes a FrameRequest and fills caller-owned FrameBuffers.

#include <optional>
#include <string>

#include "grid/grid_frame.h"

#include "render/core/camera.h"
#include "render/core/counters.h"
#include "render/core/settings.h"
#include "render/subsample/subsample_stats.h"
#include "render/texture/image.h"

namespace paprsek {

struct FrameRequest {
  Camera camera;
  RenderSettings settings;  // validated
  double time = 0;          // animation time in seconds
};

/// Output buffers owned by the caller and reused from frame to frame (the
/// renderer only resizes them when the size changes).
struct FrameBuffers {
  Image8 image;
  // With subsampling on: the adaptive grid the image was made from, over
  // the traced image (width / scale x height / scale); otherwise empty.
  grid::GridFrame grid;
  Image8 traced;  // the traced image before scaling, when scale > 1
};

struct FrameStats {
  int width = 0;
  int height = 0;
  bool cancelled = false;  // the frame was abandoned; the buffers are partial
  TraceCounters counters;
  double precomputeMs = 0;  // per-frame scene preparation (thesis 3.1.1)
  double traceMs = 0;       // tracing and shading
  double totalMs = 0;
  std::optional<SubsampleStats> subsample;  // when subsampling was on

  /// The statistics as a JSON object (for --stats and the protocol).
  std::string toJson() const;
};

}  // namespace paprsek
