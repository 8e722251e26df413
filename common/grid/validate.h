#pragma once
// Consistency of a grid frame, checked before anything trusts it (a frame
// from the network, or one built by the renderer in the tests).

#include <optional>
#include <string>

#include "grid/grid_frame.h"

namespace paprsek::grid {

inline constexpr int kMaxImageDimension = 8192;
inline constexpr int kMaxBaseDimension = 2048;
inline constexpr int kMaxDepth = 12;

/// Nothing when the frame is consistent: sizes in range, cells tiling every
/// base cell as a quadtree in preorder, sample indices in range, textured
/// cells with a texture, traced pixels matching the traced cells.
/// Otherwise what is wrong, and where.
std::optional<std::string> validate(const GridFrame& grid);

}  // namespace paprsek::grid
