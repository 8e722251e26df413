// FastScene's single-ray queries: planes and infinite solids first (they
// often bound the search), then the acceleration structures.

#include "render/accel/kdtree_traverse.h"
#include "render/accel/wide_traverse_ray.h"
#include "render/fast/column_kernels.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/kernels.h"

namespace paprsek {
namespace {

using fast::Part;
using fast::Primitive;

/// leaf(prims, tMax) gets the primitives' indices: a BVH leaf's slots (the
/// part is in leaf order) or a KD-tree leaf's references.
template <class LeafFn>
void traverse(const Part& part, const Ray& ray, float tMin, float& tMax, LeafFn&& leaf) {
  if (part.accel == AccelKind::Bvh)
    wideTraverseRay(part.wide, ray, tMin, tMax, leaf);
  else
    kdTraverse(part.kd, ray, tMin, tMax, leaf);
}

}  // namespace

bool FastScene::intersectPart(int pi, const Ray& ray, float tMin, PrimHit& hit,
                              TraceCounters& c) const {
  const Part& part = *impl_->parts[pi];
  bool found = false;
  float tMax = hit.t;
  if (!part.columns.empty()) {  // a BVH's parts in leaf order
    wideTraverseRay(part.wide, ray, tMin, tMax, [&](LeafSlots prims, float& limit) {
      found |= fast::nearestInColumns(part.columns, pi, prims, ray, tMin, hit, c);
      limit = hit.t;
      return false;
    });
    return found;
  }
  traverse(part, ray, tMin, tMax, [&](auto prims, float& limit) {
    for (uint32_t index : prims)
      found |= fast::testPrimitive(part.bounded[index], fast::primitiveId(pi, false, index), ray,
                                   tMin, hit, c);
    limit = hit.t;
    return false;
  });
  return found;
}

bool FastScene::occludedPart(int pi, const Ray& ray, float tMin, float tMax,
                             TraceCounters& c) const {
  const Part& part = *impl_->parts[pi];
  bool hit = false;
  float limit = tMax;
  if (!part.columns.empty()) {
    wideTraverseRay(part.wide, ray, tMin, limit, [&](LeafSlots prims, float&) {
      return hit = fast::crossedInColumns(part.columns, prims, ray, tMin, tMax, c);
    });
    return hit;
  }
  traverse(part, ray, tMin, limit, [&](auto prims, float&) {
    for (uint32_t index : prims)
      if (fast::occludesPrimitive(part.bounded[index], ray, tMin, tMax, c)) return hit = true;
    return false;
  });
  return hit;
}

bool FastScene::intersect(const Ray& ray, float tMin, PrimHit& hit, TraceCounters& c) const {
  bool found = false;
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    for (size_t i = 0; i < part.unbounded.size(); ++i)
      found |=
          fast::testPrimitive(part.unbounded[i], fast::primitiveId(pi, true, i), ray, tMin, hit, c);
  }
  for (int pi = 0; pi < 2; ++pi) found |= intersectPart(pi, ray, tMin, hit, c);
  return found;
}

bool FastScene::occluded(const Ray& ray, float tMin, float tMax, TraceCounters& c) const {
  for (const auto& part : impl_->parts)
    for (const Primitive& p : part->unbounded)
      if (fast::occludesPrimitive(p, ray, tMin, tMax, c)) return true;
  return occludedPart(0, ray, tMin, tMax, c) || occludedPart(1, ray, tMin, tMax, c);
}

}  // namespace paprsek
