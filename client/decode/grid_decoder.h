#pragma once
// Grid mode's payloads decoded off the GL thread: a GridFrame's coded grid
// (grid::decodeGrid, which validates it) and an assembled texture asset
// (grid::decodeTextureBitmap). Bad bytes are reported, never thrown past.

#include <memory>
#include <string>

#include "net/link_events.h"
#include "protocol/asset_assembler.h"

namespace paprsek::client {

/// Sets frame.grid, or frame.decodeError naming what was wrong, and
/// frame.decodeMs.
void decodeGridPayload(ReceivedFrame& frame);

/// The texture of an assembled asset; throws std::runtime_error naming the
/// texture and what was wrong.
event::TextureArrived decodeTexture(proto::AssembledAsset asset);

}  // namespace paprsek::client
