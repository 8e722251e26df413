#pragma once
// Primary rays through arbitrary image points, traced as SIMD packets by
// the fast tracer's packet shader: the adaptive grid's samples (recorded
// lane by lane), the pixels of its edge cells, and the pixels of its exact
// cells pinned to their corners' path. Neighbouring points are neighbours
// in the list, so the packets stay coherent.

#include <cstdint>

#include "render/core/frame.h"
#include "render/fast/packet_shader.h"

namespace paprsek {

inline constexpr int kPointLanes = 16;

/// Traces points through one packet shader, so that its shadow cache
/// carries from packet to packet, as over a tile at full quality. Made by
/// each task, with the task's counters.
class PointTracer {
 public:
  /// `primary`: the frame's primary-ray terms (FastScene::preparePrimary), or null.
  PointTracer(const FastScene& scene, const World& world, const FrameRequest& request,
              TraceCounters& counters, const PrimaryFrame* primary = nullptr);

  /// Traces up to kPointLanes points (x[i], y[i]) in image coordinates of
  /// request's size; writes colours to `out`. With `record`, also records
  /// each lane's path and lighting split.
  void trace(const float* x, const float* y, int count, Color* out,
             const PacketRecord<kPointLanes>* record = nullptr);
  /// The same, writing each point's pixel bytes at pixels[i] (storeColor).
  void trace(const float* x, const float* y, int count, uint8_t* const* pixels);

  /// Exact fill of a uniform cell's pixels [x0, x1) x [y0, y1) pinned to
  /// its corners' `path` (PacketPin), in packets of up to 4 x 4 pixels;
  /// pixels whose rays leave the path are traced fully. Writes the pixels
  /// into `image` and returns how many strayed. `known` (PacketPin): the
  /// lights per node that the path tells, null for all.
  size_t tracePinned(const SamplePath& path, int x0, int y0, int x1, int y1, Image8& image,
                     const uint32_t* known = nullptr);

 private:
  ColorPacket<kPointLanes> tracePacket(const float* x, const float* y, int count,
                                       const PacketRecord<kPointLanes>* record);
  /// Tells the shader where the packet's points lie, so that points within
  /// one screen tile test only its list (thesis 3.1.4).
  void aim(const vfloat<kPointLanes>& x, const vfloat<kPointLanes>& y);

  const FrameRequest& request_;
  const PrimaryFrame* primary_;
  PacketShader<kPointLanes> shader_;
};

}  // namespace paprsek
