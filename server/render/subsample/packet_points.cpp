#include "render/subsample/packet_points.h"

namespace paprsek {

void tracePointPacket(const FastScene& scene, const World& world, const FrameRequest& request,
                      const float* x, const float* y, int count, Color* out,
                      const PacketRecord<kPointLanes>* record, TraceCounters& counters) {
  const RenderSettings& s = request.settings;
  RayPacket<kPointLanes> rays;
  vmask<kPointLanes> active(false);
  for (int lane = 0; lane < kPointLanes; ++lane) {
    // Idle lanes repeat the first ray, so the packet's bounds stay tight.
    const int i = lane < count ? lane : 0;
    rays.set(lane, request.camera.ray(x[i], y[i], s.width, s.height));
    active[lane] = lane < count;
  }
  PacketShader<kPointLanes> shader(scene, world, s, counters);
  shader.record(record);
  const ColorPacket<kPointLanes> c = shader.trace(rays, active, 0, RayKind::Primary);
  for (int lane = 0; lane < count; ++lane) out[lane] = {c.r[lane], c.g[lane], c.b[lane]};
}

}  // namespace paprsek
