#include "protocol/stats.h"

#include <cstdio>

namespace paprsek::proto {

std::string statName(uint16_t key) {
  switch (StatKey(key)) {
    case StatKey::PrimaryRays:
      return "primary_rays";
    case StatKey::ShadowRays:
      return "shadow_rays";
    case StatKey::ReflectionRays:
      return "reflection_rays";
    case StatKey::RefractionRays:
      return "refraction_rays";
    case StatKey::IntersectionTests:
      return "intersection_tests";
    case StatKey::PrecomputeMs:
      return "precompute_ms";
    case StatKey::TraceMs:
      return "trace_ms";
    case StatKey::RenderMs:
      return "render_ms";
    case StatKey::EncodeMs:
      return "encode_ms";
    case StatKey::SamplesPerAxis:
      return "samples_per_axis";
    case StatKey::MaxDepth:
      return "max_depth";
    case StatKey::Shadows:
      return "shadows";
    case StatKey::JpegQuality:
      return "jpeg_quality";
    case StatKey::FramesDropped:
      return "frames_dropped";
    case StatKey::Clients:
      return "clients";
    case StatKey::FrameBytes:
      return "frame_bytes";
    case StatKey::AssetBytes:
      return "asset_bytes";
    case StatKey::StreamMode:
      return "stream_mode";
    case StatKey::GridWidth:
      return "grid_width";
    case StatKey::GridHeight:
      return "grid_height";
    case StatKey::GridDepth:
      return "grid_depth";
    case StatKey::GridSamples:
      return "grid_samples";
    case StatKey::GridCells:
      return "grid_cells";
    case StatKey::GridTracedPixels:
      return "grid_traced_pixels";
  }
  char text[16];
  std::snprintf(text, sizeof text, "stat_0x%04x", unsigned(key));
  return text;
}

}  // namespace paprsek::proto
