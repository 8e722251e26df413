#pragma once
// Grid mode's payloads decoded: a GridFrame's coded grid (grid::decodeGrid,
// which validates it), on a thread and a helper of its own, and an
// assembled texture asset (grid::decodeTextureBitmap). Bad bytes are
// reported, never thrown past.

#include <functional>
#include <memory>
#include <span>
#include <string>

#include "decode/worker_threads.h"
#include "grid/parallel_pair.h"
#include "net/link_events.h"
#include "protocol/asset_assembler.h"

namespace paprsek::client {

/// Decodes grid frames, each with the help of a second thread kept for it.
class GridDecoder final : private grid::ParallelPair {
 public:
  GridDecoder() : helper_(1) {}
  /// Sets frame.grid, or frame.decodeError naming what was wrong, and
  /// frame.decodeMs.
  void decode(ReceivedFrame& frame);
  /// Throws grid::GridCodecError naming what was wrong.
  std::shared_ptr<const grid::GridFrame> decode(std::span<const uint8_t> payload);

 private:
  void run(const std::function<void()>& first, const std::function<void()>& second) override;
  WorkerThreads helper_;
};

/// The texture of an assembled asset; throws std::runtime_error naming the
/// texture and what was wrong.
event::TextureArrived decodeTexture(proto::AssembledAsset asset);

}  // namespace paprsek::client
