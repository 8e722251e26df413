#pragma once
// Guarded JPEG decoding of received frames (TurboJPEG 2 has no limits of
// its own): the header must announce the frame's size, the image must be
// baseline, the decoder stops on any warning.

#include <cstdint>
#include <span>

#include "render/texture/image.h"

namespace paprsek::probe {

/// Decodes to RGB; throws std::runtime_error naming what was wrong.
Image8 decodeFrameJpeg(std::span<const uint8_t> jpeg, int width, int height);

}  // namespace paprsek::probe
