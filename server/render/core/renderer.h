#pragma once
// The one entry point every consumer calls: the server, the offline
// renderer, the tests and the benchmarks.

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "render/core/cancel.h"
#include "render/core/frame.h"
#include "render/core/thread_pool.h"
#include "render/core/tile.h"
#include "render/core/world.h"
#include "render/fast/fast_scene.h"
#include "render/fast/primary_frame.h"
#include "render/subsample/subsampler.h"

namespace paprsek {

class Renderer {
 public:
  explicit Renderer(std::shared_ptr<const Scene> scene);

  /// Renders one frame into `out` on `pool`. Returns early, marked
  /// cancelled, when `cancel` is set. `tilesDone`, when given, counts the
  /// finished tiles (progress reports). One call at a time per Renderer;
  /// many Renderers may share a scene and a pool.
  FrameStats render(const FrameRequest& request, FrameBuffers& out, ThreadPool& pool,
                    const CancelToken* cancel = nullptr, std::atomic<size_t>* tilesDone = nullptr);

  /// The object each pixel's central primary ray hits first (-1: none), at
  /// the traced size (width / scale x height / scale), row by row.
  std::vector<int32_t> objectIds(const FrameRequest& request, ThreadPool& pool);
  /// The subsampler of the last subsampled frame (its samples' objects).
  const Subsampler& subsampler() const { return subsampler_; }

  static size_t tileCount(int width, int height) { return paprsek::tileCount(width, height); }
  const Scene& scene() const { return *scene_; }

 private:
  /// Brings the per-frame scene forms up to `time` (thesis 3.1.1: what is
  /// constant during a frame is prepared once, and again only when it changes).
  void prepare(double time, const RenderSettings& settings);
  /// Brings the primary-ray terms up to the traced frame, when they change.
  void preparePrimary(const FrameRequest& traced, ThreadPool& pool);
  void renderTiles(const FrameRequest& request, Image8& image, ThreadPool& pool,
                   const CancelToken* cancel, std::atomic<size_t>* tilesDone, FrameStats& stats);
  void renderSubsampled(const FrameRequest& request, Image8& image, grid::GridFrame& grid,
                        ThreadPool& pool, const CancelToken* cancel, FrameStats& stats);

  std::shared_ptr<const Scene> scene_;
  bool animated_;  // scene_->animated(), which visits every object, once
  std::optional<World> world_;
  uint64_t worldBuilds_ = 0;  // Worlds made so far: names the current one
  std::optional<FastScene> fast_;
  uint64_t fastWorld_ = 0;   // the World fast_ was compiled from
  uint64_t fastBuilds_ = 0;  // FastScenes made so far: names the current one
  PrimaryFrame primary_;     // its memory reused from frame to frame
  /// What primary_ was made for: the same again needs no new terms.
  struct PrimaryKey {
    uint64_t fastBuild;
    Vec3 eye, forward, up;
    float tanHalfFov;
    int width, height;
    bool eyeAtOrigin, screenBounds;
    bool operator==(const PrimaryKey&) const = default;
  };
  std::optional<PrimaryKey> primaryKey_;
  std::vector<TraceCounters> tileCounters_;  // reused: one slot per tile
  Subsampler subsampler_;                    // its scratch memory, reused
};

/// Shows each traced pixel as a scale x scale block of a width x height image.
void upscale(const Image8& traced, int scale, int width, int height, Image8& out);

}  // namespace paprsek
