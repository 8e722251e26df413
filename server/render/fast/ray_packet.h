#pragma once
// A packet of N rays in structure-of-arrays layout (thesis 3.1.6: "4 rays
// against one object", generalised to the SIMD width), with the nearest hit
// found so far per lane.

#include <cstdint>

#include "render/math/ray.h"
#include "render/simd/lanes.h"

namespace paprsek {

inline constexpr int32_t kNoPrimitive = -1;

template <int N>
struct RayPacket {
  vfloat<N> ox, oy, oz;  // origins
  vfloat<N> dx, dy, dz;  // unit directions
  vfloat<N> tMin{0.0f};
  vfloat<N> tMax{std::numeric_limits<float>::infinity()};  // shrinks to the nearest hit
  vint<N> prim{kNoPrimitive};                              // primitive hit, kNoPrimitive for none
  vfloat<N> u{0.0f}, v{0.0f};                              // triangle barycentrics of the hit

  void set(int lane, const Ray& r) {
    ox[lane] = r.origin.x, oy[lane] = r.origin.y, oz[lane] = r.origin.z;
    dx[lane] = r.dir.x, dy[lane] = r.dir.y, dz[lane] = r.dir.z;
  }
  Ray ray(int lane) const {
    return {{ox[lane], oy[lane], oz[lane]}, {dx[lane], dy[lane], dz[lane]}};
  }
};

}  // namespace paprsek
