#pragma once
// Adaptive subsampling (thesis 3.2.1): trace a regular grid of samples,
// split cells whose corners disagree (object, lights, reflected objects,
// or colour beyond the contrast threshold) down to the depth limit, then
// fill each leaf cell by its outcome. The result is the image and the grid
// itself (common/grid), which the server can stream instead of the image.

#include <cstdint>
#include <vector>

#include "grid/cell_geometry.h"
#include "grid/grid_frame.h"
#include "grid/lattice_index.h"
#include "render/core/cancel.h"
#include "render/core/frame.h"
#include "render/core/thread_pool.h"
#include "render/core/world.h"
#include "render/subsample/sample_path.h"
#include "render/subsample/subsample_stats.h"
#include "render/subsample/texture_table.h"

namespace paprsek {

/// Holds the per-frame scratch memory, reused from frame to frame.
class Subsampler {
 public:
  /// Renders `request` (whose settings have subsampling on) into `image`
  /// and `grid`. `Queries` is World (the reference) or FastQueries.
  template <class Queries>
  void render(const Queries& queries, const World& world, const FrameRequest& request,
              Image8& image, grid::GridFrame& grid, ThreadPool& pool, const CancelToken* cancel,
              SubsampleStats& stats, TraceCounters& counters);

  /// The object the last frame's grid sample `sample` hit first (-1: none).
  int32_t sampleObject(uint32_t sample) const {
    const SamplePath& p = paths_[sample];
    return p.count == 0 || p.nodes[0].object == kMissCode ? -1 : int32_t(p.nodes[0].object - 1);
  }

 private:
  struct Node {
    uint32_t x, y;
    uint8_t level;
    bool edge = false;  // a leaf still mixed at the depth limit
    grid::CellFill fill = grid::CellFill::Interpolate;
    std::array<uint32_t, 4> corners;
    int32_t firstChild = -1;
  };
  template <class Queries>
  struct Frame;

  void start(const FrameRequest& request, grid::GridFrame& grid);
  uint32_t addSample(uint32_t x, uint32_t y);
  uint32_t sampleAt(uint32_t x, uint32_t y);  // shared by neighbouring cells
  std::array<const grid::Sample*, 4> cornerSamples(const Node& n) const;
  bool uniform(const Node& n) const;
  /// Whether a cell mixed at the depth limit is interpolated all the same,
  /// its corners' colours agreeing (SubsampleSettings::edgeContrast).
  bool blends(const Node& n) const;
  /// Whether one reconstruction rule serves all four corners: none
  /// textured, or all on one texture with coordinates that do not jump
  /// inside the cell.
  bool oneRule(const Node& n, const std::array<const grid::Sample*, 4>& corners) const;
  /// Whether the corners' first hits are all on one planarly mapped object.
  bool onOnePlane(const Node& n) const;
  bool canSplit(const Node& n) const;
  void split(uint32_t node);
  /// What a cell of the active level becomes: uniform (its fill), split,
  /// mixed at the limit but interpolated (blend), or mixed at the limit.
  /// Reads only; run on many cells at once.
  enum class Outcome : uint8_t { Uniform, Split, Blend, Edge };
  Outcome classify(const Node& n) const;
  void apply(uint32_t node, Outcome outcome);
  void emitLeaves(uint32_t node);
  void copyTracedPixels(const Image8& image, grid::GridFrame& grid) const;

  const RenderSettings* settings_ = nullptr;
  const World* world_ = nullptr;
  grid::GridFrame* grid_ = nullptr;
  std::vector<Node> nodes_;
  std::vector<uint32_t> active_, nextActive_;
  std::vector<Outcome> outcomes_;  // per active cell
  std::vector<uint32_t> pending_;  // samples still to trace
  // Per sample, by index; sized for the largest frame so far (sampleCount_ used).
  size_t sampleCount_ = 0;
  std::vector<std::pair<uint32_t, uint32_t>> positions_;
  std::vector<grid::Sample> samples_;
  std::vector<SamplePath> paths_;
  std::vector<SampleKey> keys_;
  // Per grid cell: mixed at the depth limit (for a Traced cell: edge-traced, else exact).
  std::vector<uint8_t> leafEdge_;
  std::vector<grid::CellBox> boxes_;  // per grid cell: its pixels
  grid::LatticeIndex shared_;
  std::vector<TraceCounters> chunkCounters_;
  std::vector<size_t> chunkStrays_;
  std::vector<uint32_t> edgePixels_;  // pixels of edge cells, traced as packets
};

}  // namespace paprsek
