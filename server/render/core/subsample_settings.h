#pragma once
// Adaptive subsampling settings (thesis 3.2.1): a regular base grid whose
// cells are split where their corner samples disagree, and what to do with
// cells that stay uniform or stay mixed at the depth limit.

#include <optional>
#include <string>

namespace paprsek {

/// A uniform cell (all four corners agree): trace its pixels against the one
/// object its corners saw (exact), or interpolate the corners bilinearly.
enum class UniformFill { Exact, Interpolate };
/// A cell still mixed at the depth limit: trace all its pixels, or fill it
/// from one corner's sample.
enum class EdgeFill { Trace, Fill };

struct SubsampleSettings {
  static constexpr int kMaxGridDimension = 2048;
  static constexpr int kMaxGridDepth = 12;

  bool enabled = false;
  int gridWidth = 80;  // base grid cells across the image
  int gridHeight = 60;
  // Splits allowed below a base cell (cells stop at one pixel anyway). One
  // by default: on every thesis scene at 80x60, tracing a mixed half cell's
  // pixels in packets gave as good a picture as splitting it to the pixel,
  // in less time ("80x60 interpolate" against "... to the pixel" in
  // docs/BENCHMARKS.md, "Adaptive subsampling").
  int depth = 1;
  UniformFill fill = UniformFill::Interpolate;
  EdgeFill edge = EdgeFill::Trace;
  bool edgeCornerObjectsOnly = false;  // edge tracing against the corners' objects only
  // Split a uniform cell when its corner colours differ by more than this
  // (largest channel difference, display space); 0 compares IDs only.
  float contrast = 0.1f;
  // With interpolation, a cell still mixed at the depth limit whose corner
  // colours (of a textured one: modulating and additive, on one texture)
  // differ by at most this is interpolated all the same; 0 traces or fills
  // every such cell, as the thesis did. Where the corners saw different
  // objects but about the same colour (a reflection's far boundary, a wall
  // behind a wall), tracing the cell's pixels changes little: on scene 2
  // at 1280x720, 80x60, 0.2 takes the frame's instructions from 139M to
  // 62M for a picture still 43.8 dB from full quality (docs/GRID.md, "Leaves").
  float edgeContrast = 0.2f;
  // The grid is all that is wanted (grid streaming: the viewer draws the
  // cells): the traced image gets the traced cells' pixels alone, the
  // others are left as they were, and with a pixel size (scale) it is not
  // blown up into the frame's image.
  bool gridOnly = false;

  std::optional<std::string> validate() const;
  bool operator==(const SubsampleSettings&) const = default;
};

}  // namespace paprsek
