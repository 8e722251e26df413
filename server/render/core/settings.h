#pragma once
// Render settings: a value type, validated once where it enters (command
// line, network), then trusted by the renderer.

#include <optional>
#include <string>

#include "render/core/subsample_settings.h"

namespace paprsek {

/// Which tracer renders: the straightforward reference (thesis chapter 2,
/// kept to test the fast paths against) or the fast one (chapter 3.1).
enum class TracerKind { Reference, Fast };
/// The fast tracer's acceleration structure (thesis 3.1.3).
enum class AccelKind { Bvh, KdTree };

struct RenderSettings {
  static constexpr int kMaxDimension = 8192;
  static constexpr int kMaxDepth = 16;
  static constexpr int kMaxSamplesPerAxis = 8;
  static constexpr int kMaxScale = 4;

  int width = 640;
  int height = 480;
  int maxDepth = 5;        // reflection/refraction recursion limit (0: primary only)
  int samplesPerAxis = 1;  // anti-aliasing: N x N samples per pixel
  bool shadows = true;
  bool textures = true;

  // The fast tracer and each of its techniques, so their effects can be
  // measured one by one.
  TracerKind tracer = TracerKind::Fast;
  AccelKind accel = AccelKind::Bvh;
  int packetWidth = 16;  // rays per SIMD packet: 1 (single rays), 4, 8 or 16
  // Test each light's last occluder first (thesis 3.1.5). Off by default:
  // with a BVH and shadow volumes it costs more tests than it saves.
  bool shadowCache = false;
  bool shadowVolumes = true;  // skip occluders that cannot lie between light and point (3.1.5)
  // Shadow rays to a light look up the scene's many spheres in that
  // light's light buffer (render/fast/light_buffer.h) instead of walking
  // the BVH; scenes of a few spheres, or of other shapes, have none.
  bool lightBuffers = true;
  // The packet kernels read per-primitive constants (triangle edges, sphere
  // radius squared and inverse, plane offsets, the eye-relative terms)
  // worked out once per frame, not at every test (3.1.1).
  bool precompute = true;
  // Primary packets with the eye at the origin: per-object terms that
  // depend only on the origin are per-frame constants (3.1.2).
  bool eyeAtOrigin = true;
  // Each render tile's primary packets test only the objects whose
  // projected bounds overlap the tile, nearest first (3.1.4).
  bool screenBounds = true;

  // The thesis's "pixel size": trace a (width / scale) x (height / scale)
  // image and show each traced pixel as a scale x scale block.
  int scale = 1;                // 1, 2 or 4
  SubsampleSettings subsample;  // adaptive subsampling (3.2.1), off by default

  /// Nothing when the settings are usable, else what is wrong with which field.
  std::optional<std::string> validate() const;

  bool operator==(const RenderSettings&) const = default;
};

}  // namespace paprsek
