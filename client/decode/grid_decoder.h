#pragma once
// Grid mode's payloads decoded: a GridFrame's coded grid (grid::decodeGrid,
// which validates it), on a thread and a helper of its own, and an
// assembled texture asset (grid::decodeTextureBitmap). Bad bytes are
// reported, never thrown past.

#include <memory>
#include <span>
#include <string>

#include "grid/parallel_pair.h"
#include "net/link_events.h"
#include "protocol/asset_assembler.h"

namespace paprsek::client {

/// Decodes grid frames, each with the help of a second thread kept for it.
class GridDecoder {
 public:
  /// Sets frame.grid, or frame.decodeError naming what was wrong, and
  /// frame.decodeMs.
  void decode(ReceivedFrame& frame);
  /// Throws grid::GridCodecError naming what was wrong.
  std::shared_ptr<const grid::GridFrame> decode(std::span<const uint8_t> payload);

 private:
  grid::ThreadPair pair_;
};

/// The texture of an assembled asset; throws std::runtime_error naming the
/// texture and what was wrong.
event::TextureArrived decodeTexture(proto::AssembledAsset asset);

}  // namespace paprsek::client
