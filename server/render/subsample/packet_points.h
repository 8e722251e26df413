#pragma once
// Primary rays through arbitrary image points, traced as SIMD packets by
// the fast tracer's packet shader: the adaptive grid's samples (recorded
// lane by lane) and the pixels of its edge cells. Neighbouring points are
// neighbours in the list, so the packets stay coherent.

#include <cstdint>

#include "render/core/frame.h"
#include "render/fast/packet_shader.h"

namespace paprsek {

inline constexpr int kPointLanes = 16;

/// Traces up to kPointLanes points (x[i], y[i]) in image coordinates of
/// request's size; writes colours to `out`. With `record`, also records
/// each lane's path and lighting split.
void tracePointPacket(const FastScene& scene, const World& world, const FrameRequest& request,
                      const float* x, const float* y, int count, Color* out,
                      const PacketRecord<kPointLanes>* record, TraceCounters& counters);

}  // namespace paprsek
