#include "render/core/tracer.h"
#include "render/fast/fast_scene.h"
#include "render/fast/fast_scene_impl.h"

namespace paprsek {

uint32_t FastScene::objectOf(int32_t prim) const { return impl_->primitive(prim).object; }

uint64_t FastScene::clearPlanes(Vec3 eye, Vec3 light) const {
  uint64_t clear = 0;
  int k = 0;
  for (const auto& part : impl_->parts)
    for (const fast::Primitive& p : part->unbounded) {
      if (k == 64) return clear;
      const float e = dot(eye - p.a, p.b), l = dot(light - p.a, p.b);
      // Kept clear of the plane by more than the rays' offsets.
      const bool oneSide =
          (e > kRayEpsilon && l > kRayEpsilon) || (e < -kRayEpsilon && l < -kRayEpsilon);
      if (p.kind == fast::Kind::Plane && !p.seeThrough && oneSide) clear |= uint64_t(1) << k;
      ++k;
    }
  return clear;
}

}  // namespace paprsek
