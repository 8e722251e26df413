#pragma once
// Reading and writing images: PNG through libpng, JPEG through TurboJPEG.

#include <filesystem>
#include <vector>

#include "render/texture/image.h"

namespace paprsek {

/// Reads a PNG or JPEG file (chosen by its contents, not its name) into RGB.
/// Grey, palette, 16-bit and alpha PNGs are converted. Throws
/// std::runtime_error naming the path and the reason.
Image8 readImage(const std::filesystem::path& path);

/// Writes an RGB PNG. Throws std::runtime_error naming the path on failure.
void writePng(const std::filesystem::path& path, const Image8& image);

/// Encodes an RGB image as baseline JPEG (4:2:0), for tests and tools.
std::vector<uint8_t> encodeJpeg(const Image8& image, int quality);
void writeJpeg(const std::filesystem::path& path, const Image8& image, int quality);

}  // namespace paprsek
