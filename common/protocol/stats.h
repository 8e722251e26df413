#pragma once
// Per-frame statistics keys (the Stats message). Clients ignore keys they
// do not know, so the server may add statistics without a version change.

#include <cstdint>
#include <string>

namespace paprsek::proto {

enum class StatKey : uint16_t {
  PrimaryRays = 0x0001,
  ShadowRays = 0x0002,
  ReflectionRays = 0x0003,
  RefractionRays = 0x0004,
  IntersectionTests = 0x0005,
  PrecomputeMs = 0x0010,
  TraceMs = 0x0011,
  RenderMs = 0x0012,
  EncodeMs = 0x0013,
  SamplesPerAxis = 0x0020,  // what the frame was rendered with
  MaxDepth = 0x0021,
  Shadows = 0x0022,
  JpegQuality = 0x0023,
  FramesDropped = 0x0030,  // this session so far: rendered or begun, not sent
  Clients = 0x0031,        // sessions on the server
  FrameBytes = 0x0040,     // the frame message (Frame or GridFrame), header included
  AssetBytes = 0x0041,     // scene-asset messages sent just before the frame
  StreamMode = 0x0042,     // the frame's form: 0 JPEG, 1 grid
  GridWidth = 0x0050,      // subsampled frames: the base grid rendered with
  GridHeight = 0x0051,
  GridDepth = 0x0052,
  GridSamples = 0x0053,       // grid samples traced
  GridCells = 0x0054,         // leaf cells
  GridTracedPixels = 0x0055,  // pixels of exactly traced cells
};

/// snake_case name ("shadow_rays"), or "stat_0x0040" for an unknown key.
std::string statName(uint16_t key);

}  // namespace paprsek::proto
