#pragma once
// Objects the adaptive grid lost: visible in the full-quality render (some
// pixel's primary ray hits them) but absent from the subsampled picture,
// where an interpolated or corner-filled cell shows only what its corner
// samples hit, and a traced cell shows what its pixels' rays hit.

#include <cstdint>
#include <functional>
#include <vector>

#include "grid/grid_frame.h"

namespace paprsek {

/// `fullIds`: the primary object of every traced-image pixel (-1: none);
/// `sampleObject(i)`: the primary object of grid sample i (-1: none).
size_t missedObjects(const std::vector<int32_t>& fullIds, const grid::GridFrame& grid,
                     const std::function<int32_t(uint32_t)>& sampleObject);

}  // namespace paprsek
