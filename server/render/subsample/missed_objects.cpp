#include "render/subsample/missed_objects.h"

#include <set>

#include "grid/cell_geometry.h"

namespace paprsek {

size_t missedObjects(const std::vector<int32_t>& fullIds, const grid::GridFrame& grid,
                     const std::function<int32_t(uint32_t)>& sampleObject) {
  std::set<int32_t> full(fullIds.begin(), fullIds.end()), shown;
  for (const grid::Cell& cell : grid.cells) {
    if (cell.fill != grid::CellFill::Traced) {
      for (uint32_t s : cell.corners) shown.insert(sampleObject(s));
      continue;
    }
    const grid::CellBox box = grid::cellBox(grid, cell);
    for (int y = box.rows.begin; y < box.rows.end; ++y)
      for (int x = box.columns.begin; x < box.columns.end; ++x)
        shown.insert(fullIds[size_t(y) * size_t(grid.width) + size_t(x)]);
  }
  size_t missed = 0;
  for (int32_t id : full) missed += id >= 0 && !shown.count(id);
  return missed;
}

}  // namespace paprsek
