#include "render/core/renderer.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "render/core/tracer_impl.h"
#include "render/fast/fast_queries.h"
#include "render/fast/fast_tracer.h"

namespace paprsek {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Renderer::Renderer(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)), animated_(scene_->animated()) {}

void Renderer::prepare(double time, const RenderSettings& settings) {
  if (!world_ || (animated_ && world_->time() != time)) {
    world_.emplace(*scene_, time);
    ++worldBuilds_;
  }
  if (settings.tracer != TracerKind::Fast) return;
  // The world may have moved while another tracer ran: compare against the
  // world the fast scene was compiled from, not against the last frame.
  FastOptions options{settings.accel, settings.precompute};
  if (fast_ && fastWorld_ == worldBuilds_ && fast_->options() == options) return;
  const FastScene* previous = fast_ ? &*fast_ : nullptr;
  FastScene next(*world_, options, previous);
  fast_.emplace(std::move(next));
  fastWorld_ = worldBuilds_;
  ++fastBuilds_;
}

void Renderer::preparePrimary(const FrameRequest& traced, ThreadPool& pool) {
  const RenderSettings& s = traced.settings;
  const Camera& c = traced.camera;
  if (s.tracer != TracerKind::Fast) return;
  const PrimaryKey key{.fastBuild = fastBuilds_,
                       .eye = c.eye(),
                       .forward = c.forward(),
                       .up = c.up(),
                       .tanHalfFov = c.tanHalfFov(),
                       .width = s.width,
                       .height = s.height,
                       .eyeAtOrigin = s.eyeAtOrigin,
                       .screenBounds = s.screenBounds};
  if (primaryKey_ == key) return;
  fast_->preparePrimary(c, s, primary_, &pool);
  primaryKey_ = key;
}

FrameStats Renderer::render(const FrameRequest& request, FrameBuffers& out, ThreadPool& pool,
                            const CancelToken* cancel, std::atomic<size_t>* tilesDone) {
  auto start = Clock::now();
  FrameStats stats;
  const RenderSettings& s = request.settings;
  stats.width = s.width, stats.height = s.height;
  prepare(request.time, s);
  // The thesis's pixel size: trace a smaller image, then show it blown up.
  FrameRequest traced = request;
  traced.settings.width = (s.width + s.scale - 1) / s.scale;
  traced.settings.height = (s.height + s.scale - 1) / s.scale;
  Image8& target = s.scale == 1 ? out.image : out.traced;
  target.resize(traced.settings.width, traced.settings.height);
  preparePrimary(traced, pool);
  stats.precomputeMs = millisecondsSince(start);

  auto traceStart = Clock::now();
  if (s.subsample.enabled) {
    renderSubsampled(traced, target, out.grid, pool, cancel, stats);
    if (tilesDone) tilesDone->store(tileCount(s.width, s.height));
  } else {
    out.grid = {};
    renderTiles(traced, target, pool, cancel, tilesDone, stats);
  }
  out.grid.scale = s.scale;
  const bool gridOnly = s.subsample.enabled && s.subsample.gridOnly;
  if (s.scale > 1 && !gridOnly) upscale(out.traced, s.scale, s.width, s.height, out.image);
  stats.cancelled = cancel && cancel->cancelled();
  stats.traceMs = millisecondsSince(traceStart);
  stats.totalMs = millisecondsSince(start);
  return stats;
}

void Renderer::renderTiles(const FrameRequest& request, Image8& image, ThreadPool& pool,
                           const CancelToken* cancel, std::atomic<size_t>* tilesDone,
                           FrameStats& stats) {
  const RenderSettings& s = request.settings;
  const World& world = *world_;
  size_t tiles = tileCount(s.width, s.height);
  tileCounters_.assign(tiles, TraceCounters{});
  std::optional<FastTracer> fast;
  if (s.tracer == TracerKind::Fast) fast.emplace(*fast_, world, request, &primary_);
  pool.parallelFor(tiles, [&](size_t index) {
    if (cancel && cancel->cancelled()) return;
    TileRect r = tileRect(index, s.width, s.height);
    TraceCounters local;
    if (fast) {
      fast->renderTile(r, image, local);
    } else {
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x)
          storeColor(image.at(x, y),
                     detail::renderPixelWith(world, world, request.camera, s, x, y, local));
    }
    tileCounters_[index] = local;
    if (tilesDone) tilesDone->fetch_add(1, std::memory_order_relaxed);
  });
  for (const TraceCounters& c : tileCounters_) stats.counters += c;
}

void Renderer::renderSubsampled(const FrameRequest& request, Image8& image, grid::GridFrame& grid,
                                ThreadPool& pool, const CancelToken* cancel, FrameStats& stats) {
  SubsampleStats& sub = stats.subsample.emplace();
  if (request.settings.tracer == TracerKind::Fast)
    subsampler_.render(FastQueries{*fast_, &primary_}, *world_, request, image, grid, pool, cancel,
                       sub, stats.counters);
  else
    subsampler_.render(*world_, *world_, request, image, grid, pool, cancel, sub, stats.counters);
}

std::vector<int32_t> Renderer::objectIds(const FrameRequest& request, ThreadPool& pool) {
  const RenderSettings& s = request.settings;
  prepare(request.time, s);
  const int w = (s.width + s.scale - 1) / s.scale, h = (s.height + s.scale - 1) / s.scale;
  std::vector<int32_t> ids(size_t(w) * size_t(h), -1);
  pool.parallelFor(size_t(h), [&](size_t y) {
    TraceCounters c;
    for (int x = 0; x < w; ++x) {
      const Ray ray = request.camera.ray(float(x) + 0.5f, float(y) + 0.5f, w, h);
      const float far = std::numeric_limits<float>::infinity();
      std::optional<Hit> hit = s.tracer == TracerKind::Fast
                                   ? FastQueries{*fast_}.intersect(ray, 0, far, c)
                                   : world_->intersect(ray, 0, far, c);
      if (hit) ids[y * size_t(w) + size_t(x)] = int32_t(hit->object);
    }
  });
  return ids;
}

void upscale(const Image8& traced, int scale, int width, int height, Image8& out) {
  out.resize(width, height);
  for (int y = 0; y < height; ++y) {
    uint8_t* row = out.at(0, y);
    for (int x = 0; x < width; ++x) std::copy_n(traced.at(x / scale, y / scale), 3, row + x * 3);
  }
}

}  // namespace paprsek
