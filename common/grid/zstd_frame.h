#pragma once
// One zstd frame with its size recorded, for the grid's wire forms. Errors
// are GridCodecError prefixed with what was being coded ("grid", "texture").

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace paprsek::grid {

std::vector<uint8_t> zstdCompress(std::span<const uint8_t> raw, const char* what);
/// Refuses a frame without a recorded size or one that decodes to more
/// than `limit` bytes before allocating anything.
std::vector<uint8_t> zstdDecompress(std::span<const uint8_t> in, size_t limit, const char* what);

}  // namespace paprsek::grid
