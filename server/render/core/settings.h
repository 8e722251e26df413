#pragma once
// Render settings: a value type, validated once where it enters (command
// line, network), then trusted by the renderer.

#include <optional>
#include <string>

namespace paprsek {

struct RenderSettings {
  static constexpr int kMaxDimension = 8192;
  static constexpr int kMaxDepth = 16;
  static constexpr int kMaxSamplesPerAxis = 8;

  int width = 640;
  int height = 480;
  int maxDepth = 5;        // reflection/refraction recursion limit (0: primary only)
  int samplesPerAxis = 1;  // anti-aliasing: N x N samples per pixel
  bool shadows = true;
  bool textures = true;

  /// Nothing when the settings are usable, else what is wrong with which field.
  std::optional<std::string> validate() const;

  bool operator==(const RenderSettings&) const = default;
};

}  // namespace paprsek
