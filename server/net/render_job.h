#pragma once
// What the scheduler and the encoder stage need from a streaming client,
// and the unit of work that passes between them. No Asio here.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "protocol/messages.h"
#include "render/core/cancel.h"
#include "render/core/frame.h"
#include "render/core/renderer.h"

namespace paprsek::net {

using Clock = std::chrono::steady_clock;

/// One frame from snapshot to write queue. The renderer, buffers and
/// cancel token belong to the client, which hands them out to one job at
/// a time.
struct RenderJob {
  explicit RenderJob(FrameRequest r) : request(std::move(r)) {}

  FrameRequest request;
  proto::FrameInfo info;  // all but the times, filled when taken
  int jpegQuality = 85;
  bool grid = false;           // sent as a GridFrame (a grid mode draft), else as a JPEG Frame
  uint64_t changeVersion = 0;  // the client's state this job was taken for
  uint64_t configVersion = 0;
  Renderer* renderer = nullptr;
  FrameBuffers* buffers = nullptr;
  int bufferIndex = 0;
  const CancelToken* cancel = nullptr;
  FrameStats stats;  // filled by the scheduler
};

class StreamClient {
 public:
  virtual ~StreamClient() = default;
  /// The frame to render now, if any. Otherwise lowers `wakeAt` to when one
  /// may become due without any message (refinement after stillness). The
  /// time is read under the client's own lock: jobs that scheduler threads
  /// take one after another get increasing animation times, however long a
  /// thread waited before asking.
  virtual std::optional<RenderJob> takeJob(Clock::time_point& wakeAt) = 0;
  /// After rendering: false drops the frame (cancelled or stale), returning
  /// its credit and buffer.
  virtual bool rendered(RenderJob& job) = 0;
  /// After encoding, on the encoder thread: queue the frame for sending.
  /// `encoded` is the JPEG, or the grid's wire form for a grid job.
  virtual void encoded(RenderJob& job, std::span<const uint8_t> encoded, double encodeMs) = 0;
  /// The job ended early: rendering (duringRender) or encoding threw, or
  /// the server is stopping. The client reports `code` and closes.
  virtual void failed(RenderJob& job, bool duringRender, proto::ErrorCode code,
                      const std::string& what) = 0;
};

}  // namespace paprsek::net
