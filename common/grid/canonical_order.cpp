#include "grid/canonical_order.h"

#include <algorithm>
#include <string>

#include "grid/grid_codec.h"
#include "grid/lattice_index.h"

namespace paprsek::grid {
namespace {

struct TreeNode {
  uint32_t x, y;
  uint8_t level;
  CellFill fill = CellFill::Interpolate;
  int32_t firstChild = -1;  // the four children are consecutive
  std::array<uint32_t, 4> corners{};
};

/// The quadtrees of a grid; the first baseWidth * baseHeight nodes are the
/// base cells in row order.
class Tree {
 public:
  /// `leaves`: how many leaves to make room for (a tree of n leaves over
  /// b base cells has (n - b) / 3 splits, four nodes each).
  Tree(const GridFrame& g, size_t leaves) : g_(g) {
    const size_t base = size_t(g.baseWidth) * size_t(g.baseHeight);
    nodes_.reserve(base + (leaves > base ? (leaves - base) / 3 * 4 : 0));
    const uint32_t span = g.cellSpan(0);
    for (uint32_t j = 0; j < uint32_t(g.baseHeight); ++j)
      for (uint32_t i = 0; i < uint32_t(g.baseWidth); ++i)
        nodes_.push_back({i * span, j * span, 0});
  }

  void split(size_t n) {
    const TreeNode p = nodes_[n];
    const uint32_t h = g_.cellSpan(p.level + 1);
    const uint8_t l = uint8_t(p.level + 1);
    nodes_[n].firstChild = int32_t(nodes_.size());
    nodes_.push_back({p.x, p.y, l}), nodes_.push_back({p.x + h, p.y, l});
    nodes_.push_back({p.x, p.y + h, l}), nodes_.push_back({p.x + h, p.y + h, l});
  }

  /// Assigns the corners in canonical order; returns the sample count.
  size_t assignCorners(std::vector<Predictor>* predictors = nullptr) {
    const uint32_t bw = uint32_t(g_.baseWidth), bh = uint32_t(g_.baseHeight);
    uint32_t next = (bw + 1) * (bh + 1);
    if (predictors) {
      // A split makes five points at most (edge midpoints may be shared).
      const size_t splits = (nodes_.size() - size_t(bw) * size_t(bh)) / 4;
      predictors->reserve(next + 5 * splits);
      basePredictors(*predictors);
    }
    auto made = [&](uint32_t sample, Predictor::Kind kind, std::array<uint32_t, 4> from) {
      if (predictors && sample == predictors->size()) predictors->push_back({kind, from});
    };
    std::vector<uint32_t> level, nextLevel;
    for (uint32_t j = 0; j < bh; ++j)
      for (uint32_t i = 0; i < bw; ++i) {
        const uint32_t tl = j * (bw + 1) + i, bl = tl + bw + 1;
        nodes_[j * bw + i].corners = {tl, tl + 1, bl, bl + 1};
        level.push_back(j * bw + i);
      }
    LatticeIndex shared;
    while (!level.empty()) {
      // Up to four shared points per split: a table sized for them keeps
      // its probe runs short.
      size_t splits = 0;
      for (uint32_t n : level) splits += nodes_[n].firstChild >= 0;
      shared.reset(4 * splits, std::max(0, g_.depth - nodes_[level[0]].level - 1));
      for (uint32_t n : level) {
        const TreeNode& p = nodes_[n];
        if (p.firstChild < 0) continue;
        const uint32_t h = g_.cellSpan(p.level + 1);
        auto at = [&](uint32_t x, uint32_t y) {
          return shared.findOrAdd(x, y, [&] { return next++; });
        };
        const auto [tl, tr, bl, br] = p.corners;
        const uint32_t top = at(p.x + h, p.y), left = at(p.x, p.y + h), mid = next++;
        const uint32_t right = at(p.x + 2 * h, p.y + h), bottom = at(p.x + h, p.y + 2 * h);
        made(top, Predictor::Mean2, {tl, tr});
        made(left, Predictor::Mean2, {tl, bl});
        made(mid, Predictor::Mean4, {tl, tr, bl, br});
        made(right, Predictor::Mean2, {tr, br});
        made(bottom, Predictor::Mean2, {bl, br});
        const uint32_t c = uint32_t(p.firstChild);
        nodes_[c].corners = {tl, top, left, mid};
        nodes_[c + 1].corners = {top, tr, mid, right};
        nodes_[c + 2].corners = {left, mid, bl, bottom};
        nodes_[c + 3].corners = {mid, right, bottom, br};
        for (uint32_t k = 0; k < 4; ++k) nextLevel.push_back(c + k);
      }
      level.swap(nextLevel);
      nextLevel.clear();
    }
    return next;
  }

  /// The base grid's corners, row by row, from their earlier neighbours.
  void basePredictors(std::vector<Predictor>& out) const {
    const uint32_t row = uint32_t(g_.baseWidth) + 1;
    out.clear();
    for (uint32_t j = 0; j <= uint32_t(g_.baseHeight); ++j)
      for (uint32_t i = 0; i < row; ++i) {
        const uint32_t n = j * row + i;
        if (i > 0 && j > 0)
          out.push_back({Predictor::Median, {n - 1, n - row, n - row - 1, 0}});
        else if (i > 0 || j > 0)
          out.push_back({Predictor::One, {i > 0 ? n - 1 : n - row, 0, 0, 0}});
        else
          out.push_back({});
      }
  }

  /// The leaves in cell order (base cells in row order, preorder within).
  std::vector<Cell> leaves() const {
    std::vector<Cell> out;
    out.reserve(nodes_.size() - (nodes_.size() - size_t(g_.baseWidth) * size_t(g_.baseHeight)) / 4);
    for (size_t b = 0; b < size_t(g_.baseWidth) * size_t(g_.baseHeight); ++b) emit(b, out);
    return out;
  }

  std::vector<TreeNode>& nodes() { return nodes_; }

 private:
  void emit(size_t n, std::vector<Cell>& out) const {
    const TreeNode& t = nodes_[n];
    if (t.firstChild >= 0) {
      for (size_t k = 0; k < 4; ++k) emit(size_t(t.firstChild) + k, out);
      return;
    }
    out.push_back({t.x, t.y, t.level, t.fill, t.corners});
  }

  const GridFrame& g_;
  std::vector<TreeNode> nodes_;
};

/// Rebuilds the tree of valid cells (they tile it in preorder).
Tree treeOfCells(const GridFrame& g) {
  Tree tree(g, g.cells.size());
  size_t next = 0;
  auto build = [&](auto&& self, size_t n) -> void {
    const Cell& c = g.cells[next];
    if (c.level > tree.nodes()[n].level) {
      tree.split(n);
      const size_t first = size_t(tree.nodes()[n].firstChild);
      for (size_t k = 0; k < 4; ++k) self(self, first + k);
      return;
    }
    tree.nodes()[n].fill = c.fill;
    ++next;
  };
  for (size_t b = 0; b < size_t(g.baseWidth) * size_t(g.baseHeight); ++b) build(build, b);
  return tree;
}

class BitReader {
 public:
  explicit BitReader(std::span<const uint8_t> bits) : bits_(bits) {}
  uint32_t take(int n) {
    uint32_t v = 0;
    for (int i = 0; i < n; ++i, ++at_) {
      if (at_ / 8 >= bits_.size()) throw GridCodecError("grid: the split structure is truncated");
      v |= uint32_t((bits_[at_ / 8] >> (at_ % 8)) & 1u) << i;
    }
    return v;
  }

 private:
  std::span<const uint8_t> bits_;
  size_t at_ = 0;
};

}  // namespace

std::vector<uint8_t> encodeStructure(const GridFrame& g) {
  Tree tree = treeOfCells(g);
  std::vector<uint8_t> bits;
  size_t at = 0;
  auto put = [&](uint32_t v, int n) {
    for (int i = 0; i < n; ++i, ++at) {
      if (at % 8 == 0) bits.push_back(0);
      bits.back() |= uint8_t(((v >> i) & 1u) << (at % 8));
    }
  };
  auto walk = [&](auto&& self, size_t n) -> void {
    const TreeNode& t = tree.nodes()[n];
    put(t.firstChild >= 0, 1);
    if (t.firstChild < 0) return put(uint32_t(t.fill), 2);
    for (size_t k = 0; k < 4; ++k) self(self, size_t(t.firstChild) + k);
  };
  for (size_t b = 0; b < size_t(g.baseWidth) * size_t(g.baseHeight); ++b) walk(walk, b);
  return bits;
}

size_t decodeStructure(std::span<const uint8_t> bits, GridFrame& g, size_t maxCells,
                       std::vector<Predictor>* predictors) {
  // A leaf takes three bits at least: room for no more than the bits hold.
  Tree tree(g, std::min(maxCells, bits.size() * 8 / 3));
  BitReader in(bits);
  size_t leaves = 0;
  auto walk = [&](auto&& self, size_t n) -> void {
    if (in.take(1)) {
      if (tree.nodes()[n].level >= g.depth)
        throw GridCodecError("grid: a cell splits below the depth limit " +
                             std::to_string(g.depth));
      tree.split(n);
      const size_t first = size_t(tree.nodes()[n].firstChild);
      for (size_t k = 0; k < 4; ++k) self(self, first + k);
      return;
    }
    if (++leaves > maxCells) throw GridCodecError("grid: more cells than announced");
    tree.nodes()[n].fill = CellFill(in.take(2));
  };
  for (size_t b = 0; b < size_t(g.baseWidth) * size_t(g.baseHeight); ++b) walk(walk, b);
  const size_t samples = tree.assignCorners(predictors);
  g.cells = tree.leaves();
  return samples;
}

std::optional<std::vector<Predictor>> canonicalPredictors(const GridFrame& g) {
  Tree tree = treeOfCells(g);
  std::vector<Predictor> predictors;
  const size_t samples = tree.assignCorners(&predictors);
  if (samples != g.samples.size() || tree.leaves() != g.cells) return std::nullopt;
  return predictors;
}

bool hasCanonicalOrder(const GridFrame& g) { return canonicalPredictors(g).has_value(); }

}  // namespace paprsek::grid
