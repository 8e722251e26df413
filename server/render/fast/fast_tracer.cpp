#include "render/fast/fast_tracer.h"

#include <algorithm>

#include "render/core/tracer_impl.h"
#include "render/fast/fast_queries.h"
#include "render/fast/packet_bytes.h"
#include "render/fast/packet_shader.h"
#include "render/fast/primary_rays.h"

namespace paprsek {
namespace {

/// Packet footprints on the image: 4x4, 4x2 or 2x2 pixels.
constexpr int blockWidth(int n) { return n >= 8 ? 4 : 2; }

}  // namespace

void FastTracer::renderTile(const TileRect& tile, Image8& image, TraceCounters& counters) const {
  switch (request_.settings.packetWidth) {
    case 4:
      renderPackets<4>(tile, image, counters);
      break;
    case 8:
      renderPackets<8>(tile, image, counters);
      break;
    case 16:
      renderPackets<16>(tile, image, counters);
      break;
    default:
      renderSingleRays(tile, image, counters);
      break;
  }
}

void FastTracer::renderSingleRays(const TileRect& tile, Image8& image,
                                  TraceCounters& counters) const {
  const RenderSettings& s = request_.settings;
  const FastQueries queries{scene_};
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x)
      storeColor(image.at(x, y),
                 detail::renderPixelWith(queries, world_, request_.camera, s, x, y, counters));
}

template <int N>
void FastTracer::renderPackets(const TileRect& tile, Image8& image, TraceCounters& counters) const {
  const RenderSettings& s = request_.settings;
  PacketShader<N> shader(scene_, world_, s, counters);
  shader.primary(primary_);
  const int64_t listed =
      primary_ && primary_->screenBounds ? int64_t(primary_->tiles.tileAt(tile.x0, tile.y0)) : -1;
  constexpr int bw = blockWidth(N), bh = N / bw;
  const int n = s.samplesPerAxis;
  const float inv = 1.0f / float(n * n);
  const vfloat<N> laneX([](int lane) { return float(lane % bw); });
  const vfloat<N> laneY([](int lane) { return float(lane / bw); });
  for (int by = tile.y0; by < tile.y1; by += bh)
    for (int bx = tile.x0; bx < tile.x1; bx += bw) {
      vmask<N> inside(false);
      for (int lane = 0; lane < N; ++lane)
        inside[lane] = bx + lane % bw < tile.x1 && by + lane / bw < tile.y1;
      shader.footprint({listed, float(bx), float(by), float(std::min(bx + bw, tile.x1)),
                        float(std::min(by + bh, tile.y1))});
      ColorPacket<N> sum;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const vfloat<N> px = laneX + (float(bx) + (float(i) + 0.5f) / float(n));
          const vfloat<N> py = laneY + (float(by) + (float(j) + 0.5f) / float(n));
          const RayPacket<N> rays = primaryRays<N>(request_.camera, px, py, s.width, s.height);
          sum.addScaled(shader.trace(rays, inside, 0, RayKind::Primary), vfloat<N>(1.0f), inside);
        }
      sum.r *= inv, sum.g *= inv, sum.b *= inv;
      const PacketBytes<N> bytes(sum);
      const int columns = std::min(bw, tile.x1 - bx), rows = std::min(bh, tile.y1 - by);
      for (int j = 0; j < rows; ++j) bytes.storeRow(j * bw, columns, image.at(bx, by + j));
    }
}

}  // namespace paprsek
