#include "render/core/renderer.h"

#include <chrono>

#include "render/core/tracer_impl.h"
#include "render/fast/fast_tracer.h"

namespace paprsek {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Renderer::Renderer(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {}

void Renderer::prepare(double time, const RenderSettings& settings) {
  bool moved = !world_ || (scene_->animated() && world_->time() != time);
  if (moved) world_.emplace(*scene_, time);
  if (settings.tracer != TracerKind::Fast) return;
  FastOptions options{settings.accel};
  if (fast_ && !moved && fast_->options().accel == options.accel) return;
  const FastScene* previous = fast_ ? &*fast_ : nullptr;
  FastScene next(*world_, options, previous);
  fast_.emplace(std::move(next));
}

FrameStats Renderer::render(const FrameRequest& request, FrameBuffers& out, ThreadPool& pool,
                            const CancelToken* cancel, std::atomic<size_t>* tilesDone) {
  auto start = Clock::now();
  FrameStats stats;
  const RenderSettings& s = request.settings;
  stats.width = s.width, stats.height = s.height;
  prepare(request.time, s);
  const World& world = *world_;
  out.image.resize(s.width, s.height);
  stats.precomputeMs = millisecondsSince(start);

  auto traceStart = Clock::now();
  size_t tiles = tileCount(s.width, s.height);
  tileCounters_.assign(tiles, TraceCounters{});
  std::optional<FastTracer> fast;
  if (s.tracer == TracerKind::Fast) fast.emplace(*fast_, world, request);
  pool.parallelFor(tiles, [&](size_t index) {
    if (cancel && cancel->cancelled()) return;
    TileRect r = tileRect(index, s.width, s.height);
    TraceCounters local;
    if (fast) {
      fast->renderTile(r, out.image, local);
    } else {
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x)
          storeColor(out.image.at(x, y),
                     detail::renderPixelWith(world, world, request.camera, s, x, y, local));
    }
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
