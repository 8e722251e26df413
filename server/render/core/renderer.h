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
#include "render/core/world.h"

namespace paprsek {

class Renderer {
 public:
  static constexpr int kTileSize = 16;

  explicit Renderer(std::shared_ptr<const Scene> scene);

  /// Renders one frame into `out` on `pool`. Returns early, marked
  /// cancelled, when `cancel` is set. `tilesDone`, when given, counts the
  /// finished tiles (progress reports). One call at a time per Renderer;
  /// many Renderers may share a scene and a pool.
  FrameStats render(const FrameRequest& request, FrameBuffers& out, ThreadPool& pool,
                    const CancelToken* cancel = nullptr, std::atomic<size_t>* tilesDone = nullptr);

  static size_t tileCount(int width, int height);
  const Scene& scene() const { return *scene_; }

 private:
  const World& worldAt(double time);

  std::shared_ptr<const Scene> scene_;
  std::optional<World> world_;
  std::vector<TraceCounters> tileCounters_;  // reused: one slot per tile
};

}  // namespace paprsek
