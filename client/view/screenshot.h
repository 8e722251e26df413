#pragma once
// Reads back the window's pixels and saves them as PNG.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace paprsek::client {

struct Pixels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // rows top to bottom
};

/// How a framebuffer holds its picture: in GL's order (the window), or top
/// row first (the grid view's target).
enum class StoredRows { BottomUp, TopDown };

/// The current read framebuffer's pixels (call before the HUD is drawn to
/// keep it out of the picture).
Pixels readFramebuffer(int width, int height, StoredRows stored = StoredRows::BottomUp);

/// Throws std::runtime_error naming the file when it cannot be written.
void savePng(const std::filesystem::path& path, const Pixels& pixels);

}  // namespace paprsek::client
