#pragma once
// A GridFrame's picture made in software exactly as the client makes it:
// the grid decoded (grid::decodeGrid), reconstructed by the grid's rule
// (grid::reconstruct) with the scene's textures, each traced pixel shown
// as a scale x scale block.

#include <cstdint>
#include <span>

#include "grid/reconstruct.h"
#include "protocol/messages.h"
#include "render/texture/image.h"

namespace paprsek::probe {

/// Throws std::runtime_error naming what was wrong: a grid that does not
/// decode, does not fit the frame's size, or needs textures it lacks.
Image8 reconstructGridFrame(std::span<const uint8_t> grid, const proto::FrameInfo& info,
                            const grid::TextureSource* textures);

}  // namespace paprsek::probe
