#pragma once
// JPEG compression of rendered frames (libjpeg-turbo, TurboJPEG 2 API).

#include <cstdint>
#include <vector>

#include "render/texture/image.h"

namespace paprsek::stream {

/// Compresses an RGB image to baseline 4:2:0 JPEG into `out` (resized to
/// the JPEG's length; its capacity is reused across calls). Uses one
/// TurboJPEG handle per calling thread, created on first use, since a
/// handle costs about 2 ms to make. Throws std::runtime_error on failure.
void encodeJpeg420(const Image8& image, int quality, std::vector<uint8_t>& out);

}  // namespace paprsek::stream
