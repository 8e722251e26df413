#pragma once
// What one frame asks for and what it reports: the renderer's entry point
// (renderer.h) takes a FrameRequest and fills caller-owned FrameBuffers.

#include <string>

#include "render/core/camera.h"
#include "render/core/counters.h"
#include "render/core/settings.h"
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
};

struct FrameStats {
  int width = 0;
  int height = 0;
  bool cancelled = false;  // the frame was abandoned; the buffers are partial
  TraceCounters counters;
  double precomputeMs = 0;  // per-frame scene preparation (thesis 3.1.1)
  double traceMs = 0;       // tracing and shading
  double totalMs = 0;

  /// The statistics as a JSON object (for --stats and the protocol).
  std::string toJson() const;
};

}  // namespace paprsek
