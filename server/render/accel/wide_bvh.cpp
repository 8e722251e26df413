#include "render/accel/wide_bvh.h"

#include <algorithm>
#include <limits>

namespace paprsek {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

WideNode emptyNode() {
  WideNode n{};
  for (int i = 0; i < WideNode::kWidth; ++i) {
    n.loX[i] = n.loY[i] = n.loZ[i] = kInf;
    n.hiX[i] = n.hiY[i] = n.hiZ[i] = -kInf;
    n.child[i] = 0;
    n.count[i] = 0;
  }
  return n;
}

float area(const BvhNode& n) { return Aabb{n.lo, n.hi}.surfaceArea(); }

}  // namespace

uint32_t WideBvh::collapseNode(const Bvh& bvh, uint32_t binary, int depth) {
  depth_ = std::max(depth_, depth);
  const std::span<const BvhNode> in = bvh.nodes();
  // The binary subtrees this wide node's children stand for: open the
  // inner one with the largest surface (the likeliest to be entered).
  uint32_t kids[WideNode::kWidth];
  int used = 0;
  if (in[binary].isLeaf()) {
    kids[used++] = binary;
  } else {
    kids[used++] = in[binary].offset;
    kids[used++] = in[binary].offset + 1;
  }
  while (used < WideNode::kWidth) {
    int best = -1;
    for (int i = 0; i < used; ++i)
      if (!in[kids[i]].isLeaf() && (best < 0 || area(in[kids[i]]) > area(in[kids[best]]))) best = i;
    if (best < 0) break;
    const uint32_t first = in[kids[best]].offset;
    kids[best] = first;
    kids[used++] = first + 1;
  }
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.push_back(emptyNode());
  nodes_[index].used = uint32_t(used);
  for (int i = 0; i < used; ++i) {
    const BvhNode& k = in[kids[i]];
    WideNode& n = nodes_[index];
    n.loX[i] = k.lo.x, n.loY[i] = k.lo.y, n.loZ[i] = k.lo.z;
    n.hiX[i] = k.hi.x, n.hiY[i] = k.hi.y, n.hiZ[i] = k.hi.z;
    n.count[i] = k.count;
    n.child[i] = k.isLeaf() ? k.offset : 0;
  }
  for (int i = 0; i < used; ++i)
    if (!in[kids[i]].isLeaf()) {
      const uint32_t c = collapseNode(bvh, kids[i], depth + 1);
      nodes_[index].child[i] = c;  // after the call: nodes_ may have moved
    }
  return index;
}

WideBvh WideBvh::collapse(const Bvh& bvh) {
  WideBvh w;
  if (bvh.empty()) return w;
  w.nodes_.reserve(bvh.nodes().size() / 4 + 1);
  w.collapseNode(bvh, 0, 1);
  w.order_.assign(bvh.order().begin(), bvh.order().end());
  return w;
}

}  // namespace paprsek
