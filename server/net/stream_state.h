#pragma once
// One client's streaming state, shared by its session (which writes the
// newest camera, settings and scene as they arrive) and the scheduler
// (which takes render jobs from it). Holds the flow-control credits, the
// refinement progress and the render resources the jobs borrow. Latest
// wins: only the newest state is ever rendered.

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "net/animation_clock.h"
#include "net/render_job.h"
#include "net/scene_catalog.h"
#include "protocol/messages.h"

namespace paprsek::net {

/// What one encoded frame puts on the wire, in order.
struct FinishedFrame {
  SharedBytes assets;          // the scene's textures, before its first grid frame; else null
  std::vector<uint8_t> frame;  // Frame or GridFrame
  std::vector<uint8_t> stats;
};

class StreamState {
 public:
  StreamState(const SceneCatalog& catalog, const std::atomic<int>& clients, size_t scene,
              Clock::time_point now);

  // ---- the session's side; every call counts as a change
  proto::SessionSettings settings() const;
  size_t sceneIndex() const;
  void setCamera(const proto::SetCamera& m, const Camera& camera, Clock::time_point now);
  void setSettings(uint32_t sequence, const proto::SessionSettings& s,
                   std::optional<double> animationTime, Clock::time_point now);
  void selectScene(size_t index, Clock::time_point now);
  /// Returns the frame's credit; false when the frame is not in flight.
  bool ack(uint32_t frameNumber);
  /// No more jobs; cancels the one being rendered.
  void close();

  // ---- the scheduler's and encoder's side
  std::optional<RenderJob> takeJob(Clock::time_point& wakeAt);
  bool rendered(RenderJob& job);
  /// The messages for an encoded job (nothing once closed, or when a newer
  /// frame has gone out): the Frame (or GridFrame, with the scene's assets
  /// first when this session has not had them since it chose the scene)
  /// and Stats. Frees the job's buffer.
  std::optional<FinishedFrame> finishFrame(RenderJob& job, std::span<const uint8_t> encoded,
                                           double encodeMs);
  /// Rendering (duringRender) or encoding failed: the job's buffer and
  /// credit come back.
  void abandon(const RenderJob& job, bool duringRender);

 private:
  void changed(Clock::time_point now, bool config);
  /// A job's frame will not be sent: its buffer and credit come back.
  void drop(const RenderJob& job);
  bool animating() const;
  std::optional<proto::FrameKind> dueKind(Clock::time_point now, Clock::time_point& wakeAt) const;
  RenderJob makeJob(proto::FrameKind kind, int buffer, Clock::time_point now);
  /// Grid mode sends drafts as grids; refinements stay images.
  bool isGridJob(proto::FrameKind kind) const;
  /// Whether the scene's grid assets are built; starts building them if not.
  bool gridAssetsReady() const;
  std::vector<uint8_t> statsMessage(const RenderJob& job, size_t frameBytes,
                                    size_t assetBytes) const;

  mutable std::mutex mutex_;
  const SceneCatalog& catalog_;
  const std::atomic<int>& clients_;

  // The newest input.
  std::optional<Camera> camera_;
  uint32_t cameraSequence_ = 0;
  uint64_t clientTimeUs_ = 0;
  proto::SessionSettings settings_;
  uint32_t settingsSequence_ = 0;
  size_t scene_;
  AnimationClock clock_;

  // What has been done for it. changeVersion_ counts every change;
  // configVersion_ only settings and scene changes, which cancel any frame
  // in progress (camera moves cancel only refinements, or continuous motion
  // would starve the stream of drafts).
  uint64_t changeVersion_ = 0;
  uint64_t configVersion_ = 0;
  Clock::time_point lastChange_;
  bool draftTaken_ = false;
  proto::FrameKind refinedTo_ = proto::FrameKind::Draft;

  // Flow control: a credit is taken when a job starts and comes back with
  // the client's ack (or when the job is dropped).
  int credits_ = proto::kFramesInFlight;
  std::vector<uint32_t> unacked_;
  uint32_t nextFrame_ = 1;
  uint32_t newestSent_ = 0;  // frames go out in increasing numbers
  uint64_t dropped_ = 0;
  // The scene whose assets this session has sent since it chose the scene.
  std::optional<size_t> assetsSent_;
  bool closed_ = false;

  // Borrowed by one job at a time (buffers: one per credit).
  std::unique_ptr<Renderer> renderer_;
  size_t rendererScene_ = 0;
  std::array<FrameBuffers, proto::kFramesInFlight> buffers_;
  std::array<bool, proto::kFramesInFlight> busy_{};
  bool rendering_ = false;
  proto::FrameKind renderingKind_ = proto::FrameKind::Draft;
  CancelToken cancel_;
};

}  // namespace paprsek::net
