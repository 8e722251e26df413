#include "render/core/renderer.h"

#include <chrono>

#include "render/core/tracer.h"

namespace paprsek {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct TileRect {
  int x0, y0, x1, y1;
};

TileRect tileRect(size_t index, int width, int height) {
  int tilesX = (width + Renderer::kTileSize - 1) / Renderer::kTileSize;
  int tx = int(index % size_t(tilesX)), ty = int(index / size_t(tilesX));
  int x0 = tx * Renderer::kTileSize, y0 = ty * Renderer::kTileSize;
  return {x0, y0, std::min(x0 + Renderer::kTileSize, width),
          std::min(y0 + Renderer::kTileSize, height)};
}

/// One pixel: the mean of N x N regularly placed primary rays.
Color renderPixel(const World& world, const FrameRequest& req, int x, int y, TraceCounters& c) {
  const RenderSettings& s = req.settings;
  int n = s.samplesPerAxis;
  Color sum;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float px = float(x) + (float(i) + 0.5f) / float(n);
      float py = float(y) + (float(j) + 0.5f) / float(n);
      sum += traceRay(world, req.camera.ray(px, py, s.width, s.height), 0, RayKind::Primary, s, c);
    }
  return sum / float(n * n);
}

}  // namespace

Renderer::Renderer(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {}

size_t Renderer::tileCount(int width, int height) {
  return size_t((width + kTileSize - 1) / kTileSize) * size_t((height + kTileSize - 1) / kTileSize);
}

const World& Renderer::worldAt(double time) {
  if (!world_ || (scene_->animated() && world_->time() != time)) world_.emplace(*scene_, time);
  return *world_;
}

FrameStats Renderer::render(const FrameRequest& request, FrameBuffers& out, ThreadPool& pool,
                            const CancelToken* cancel, std::atomic<size_t>* tilesDone) {
  auto start = Clock::now();
  FrameStats stats;
  const RenderSettings& s = request.settings;
  stats.width = s.width, stats.height = s.height;
  const World& world = worldAt(request.time);
  out.image.resize(s.width, s.height);
  stats.precomputeMs = millisecondsSince(start);

  auto traceStart = Clock::now();
  size_t tiles = tileCount(s.width, s.height);
  tileCounters_.assign(tiles, TraceCounters{});
  pool.parallelFor(tiles, [&](size_t index) {
    if (cancel && cancel->cancelled()) return;
    TileRect r = tileRect(index, s.width, s.height);
    TraceCounters local;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        storeColor(out.image.at(x, y), renderPixel(world, request, x, y, local));
    tileCounters_[index] = local;
    if (tilesDone) tilesDone->fetch_add(1, std::memory_order_relaxed);
  });
  for (const TraceCounters& c : tileCounters_) stats.counters += c;
  stats.cancelled = cancel && cancel->cancelled();
  stats.traceMs = millisecondsSince(traceStart);
  stats.totalMs = millisecondsSince(start);
  return stats;
}

}  // namespace paprsek
