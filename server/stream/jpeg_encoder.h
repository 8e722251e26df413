#pragma once
// JPEG compression of rendered frames (libjpeg-turbo).

#include <cstdint>
#include <vector>

#include "render/texture/image.h"

namespace paprsek::stream {

/// Compresses an RGB image to baseline 4:2:0 JPEG into `out` (resized to
/// the JPEG's length; its capacity is reused across calls), the bytes
/// TurboJPEG's tjCompress2 makes (its DCT choice, standard tables) plus a
/// restart marker after every row of MCUs: a decoder can then cut the
/// picture into bands of rows and decode them in parallel, and any other
/// decoder reads it as one picture. One compressor per calling thread,
/// made on first use. Throws std::runtime_error on failure.
void encodeJpeg420(const Image8& image, int quality, std::vector<uint8_t>& out);

}  // namespace paprsek::stream
