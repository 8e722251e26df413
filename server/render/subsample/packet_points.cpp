#include "render/subsample/packet_points.h"

#include <algorithm>

#include "render/fast/packet_bytes.h"
#include "render/fast/primary_rays.h"

namespace paprsek {
PointTracer::PointTracer(const FastScene& scene, const World& world, const FrameRequest& request,
                         TraceCounters& counters, const PrimaryFrame* primary)
    : request_(request), primary_(primary), shader_(scene, world, request.settings, counters) {
  shader_.primary(primary);
}

void PointTracer::aim(const vfloat<kPointLanes>& x, const vfloat<kPointLanes>& y) {
  PacketFootprint f{-1, stdx::hmin(x), stdx::hmin(y), stdx::hmax(x), stdx::hmax(y)};
  const RenderSettings& s = request_.settings;
  // A tile's list holds every object a ray through one of its points can
  // meet: the tile of the smallest coordinates must hold the largest too.
  if (primary_ && primary_->screenBounds && f.x0 >= 0 && f.y0 >= 0 && f.x1 < float(s.width) &&
      f.y1 < float(s.height)) {
    const size_t first = primary_->tiles.tileAt(int(f.x0), int(f.y0));
    if (first == primary_->tiles.tileAt(int(f.x1), int(f.y1))) f.tile = int64_t(first);
  }
  shader_.footprint(f);
}

void PointTracer::trace(const float* x, const float* y, int count, Color* out,
                        const PacketRecord<kPointLanes>* record) {
  const ColorPacket<kPointLanes> c = tracePacket(x, y, count, record);
  for (int lane = 0; lane < count; ++lane) out[lane] = {c.r[lane], c.g[lane], c.b[lane]};
}

void PointTracer::trace(const float* x, const float* y, int count, uint8_t* const* pixels) {
  const PacketBytes<kPointLanes> bytes(tracePacket(x, y, count, nullptr));
  for (int lane = 0; lane < count; ++lane) bytes.store(lane, pixels[lane]);
}

ColorPacket<kPointLanes> PointTracer::tracePacket(const float* x, const float* y, int count,
                                                  const PacketRecord<kPointLanes>* record) {
  const RenderSettings& s = request_.settings;
  vfloat<kPointLanes> px, py;
  vmask<kPointLanes> active(false);
  for (int lane = 0; lane < kPointLanes; ++lane) {
    // Idle lanes repeat the first ray, so the packet's bounds stay tight.
    const int i = lane < count ? lane : 0;
    px[lane] = x[i], py[lane] = y[i];
    active[lane] = lane < count;
  }
  const RayPacket<kPointLanes> rays =
      primaryRays<kPointLanes>(request_.camera, px, py, s.width, s.height);
  aim(px, py);
  shader_.pin(nullptr);
  shader_.record(record);
  const ColorPacket<kPointLanes> c = shader_.trace(rays, active, 0, RayKind::Primary);
  shader_.record(nullptr);
  return c;
}

size_t PointTracer::tracePinned(const SamplePath& path, int x0, int y0, int x1, int y1,
                                Image8& image, const uint32_t* known) {
  constexpr int N = kPointLanes;
  const RenderSettings& s = request_.settings;
  size_t strays = 0;
  const int bw = std::min(x1 - x0, 4);
  // Lane k is pixel (k % bw, k / bw) of its block.
  const vfloat<N> laneX([&](int k) { return float(k % bw); });
  const vfloat<N> laneY([&](int k) { return float(k / bw); });
  for (int by = y0; by < y1;) {
    const int bh = std::min(y1 - by, N / bw);
    for (int bx = x0; bx < x1; bx += bw) {
      const int w = std::min(bw, x1 - bx);
      PacketPin<N> pin;
      pin.path = &path;
      pin.known = known;
      pin.lanes = laneX < float(w) && laneY < float(bh);
      vfloat<N> px(float(bx) + 0.5f), py(float(by) + 0.5f);  // idle lanes repeat the first ray
      where(pin.lanes, px) = laneX + (float(bx) + 0.5f);
      where(pin.lanes, py) = laneY + (float(by) + 0.5f);
      const RayPacket<N> rays = primaryRays<N>(request_.camera, px, py, s.width, s.height);
      // Pinned rays test the path's objects alone, not the tile's list:
      // without a footprint the few that cannot (mesh triangles) walk the BVH.
      shader_.footprint({});
      shader_.pin(&pin);
      const ColorPacket<N> c = shader_.trace(rays, pin.lanes, 0, RayKind::Primary);
      shader_.pin(nullptr);
      const vmask<N> followed = pin.followed();
      const PacketBytes<N> bytes(c);
      if (stdx::all_of(followed || !pin.lanes)) {  // the usual case: no pixel strayed
        for (int j = 0; j < bh; ++j) bytes.storeRow(j * bw, w, image.at(bx, by + j));
        continue;
      }
      float xs[N], ys[N];
      uint8_t* strayed[N];
      int n = 0;
      for (int j = 0; j < bh; ++j) {
        uint8_t* p = image.at(bx, by + j);
        for (int i = 0, lane = j * bw; i < w; ++i, ++lane, p += 3) {
          if (followed[lane]) {
            bytes.store(lane, p);
            continue;
          }
          xs[n] = px[lane], ys[n] = py[lane], strayed[n++] = p;
        }
      }
      if (n == 0) continue;
      strays += size_t(n);
      trace(xs, ys, n, strayed);
    }
    by += bh;
  }
  return strays;
}

}  // namespace paprsek
