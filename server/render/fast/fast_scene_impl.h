#pragma once
// FastScene's internals, shared by its build, single-ray and packet files.

#include <memory>
#include <vector>

#include "render/accel/bvh.h"
#include "render/accel/kdtree.h"
#include "render/accel/wide_bvh.h"
#include "render/fast/fast_scene.h"
#include "render/fast/light_buffer.h"
#include "render/fast/sphere_columns.h"
#include "render/geometry/mesh.h"

namespace paprsek::fast {

/// More bounded primitives than a core's cache holds (about 2 MB of them):
/// past this, the walks and shading wait on memory more than on arithmetic.
inline constexpr size_t kManyPrimitives = size_t(1) << 15;

/// Static parts of at least this many spheres, and nothing else, get a
/// light buffer per light. Fewer are walked as fast or faster (spheres on
/// a lattice, paprsek-bench --section objects with and without light
/// buffers: 64 and 200 spheres 15 % slower with, 400 and 700 the same,
/// 1,500 6 % faster, 3,000 17 %).
inline constexpr size_t kLightBufferMinSpheres = 700;

/// Parts of at most this many packed primitives are tested whole.
inline constexpr uint32_t kTestWholeLimit = 8;

enum class Kind : uint8_t { Sphere, Triangle, MeshTriangle, Plane, Generic };

/// What a primitive's kernel needs, and where its surface details come from.
struct Primitive {
  Kind kind;
  uint32_t object;     // scene object id
  uint32_t element;    // triangle index within a mesh
  const Shape* shape;  // the source shape (at rest; see offset) or, for generics, as placed
  Vec3 offset;         // motion offset of the object at this frame
  // Sphere: a = centre, b.x = radius (precomputed: b.y = 1 / |radius|, b.z = radius^2);
  // triangle: vertices; plane: a = point, b = normal (c.x = a.b precomputed).
  Vec3 a, b, c;
  uint32_t material = 0;    // sphere, plane and triangle primitives: their material
  bool textured = false;    // that material has a texture (shading then needs uv)
  bool seeThrough = false;  // that material refracts: rays go on beyond it
};

/// What the packet kernels of spheres and triangles read, kept beside
/// its neighbours in leaf order so a leaf's primitives share cache lines.
/// Triangle: the first vertex and the edges from it (as
/// detail::intersectTriangle works them out), or without precompute the
/// three vertices; sphere: a = centre, e1.x = radius (e1.y = radius^2
/// precomputed). Other primitives are tested through Part::bounded.
struct PackedPrimitive {
  enum Kind : uint32_t { Other, Triangle, Sphere };
  Vec3 a, e1, e2;
  uint32_t kind : 2 = Other;  // a Kind
  uint32_t slot : 30 = 0;     // sphere: its index in Part::spheres
};

/// One acceleration structure with its primitives: the static objects
/// (built once per scene) or the moving ones (rebuilt every frame).
struct Part {
  std::vector<Primitive> bounded;       // indexed by the structure's leaves (BVH: in leaf order)
  std::vector<PackedPrimitive> packed;  // BVH: one per bounded primitive
  std::vector<Primitive> unbounded;     // planes and infinite solids, tested by every ray
  // A few cheap primitives (spheres, triangles) cost less tested whole by
  // a packet than walked to: the packet walk then skips the BVH.
  bool testWhole = false;
  AccelKind accel = AccelKind::Bvh;
  // Each primitive's constants worked out at build (FastOptions::precompute):
  // once per frame for moving objects, once per scene for static ones.
  bool precomputed = true;
  std::vector<uint32_t> spheres;  // BVH: the packed slots of the spheres
  bool allSpheres = false;        // BVH: every primitive a sphere (its slot its index)
  // BVH of many spheres (kManyPrimitives), precomputed: their columns;
  // empty otherwise. Below that the packed primitives serve as well.
  SphereColumns columns;
  Bvh bvh;
  WideBvh wide;  // the BVH collapsed for coherent packets
  KdTree kd;
};

/// The primitive's box (as placed at this frame).
Aabb primitiveBounds(const Primitive& p);

/// Primitive ids in PrimHit: part (0 static, 1 moving) in bit 30,
/// unbounded flag in bit 29, index below.
constexpr int32_t kPartBit = 1 << 30;
constexpr int32_t kUnboundedBit = 1 << 29;
constexpr int32_t kIndexMask = kUnboundedBit - 1;

inline int32_t primitiveId(int part, bool unbounded, size_t index) {
  return (part ? kPartBit : 0) | (unbounded ? kUnboundedBit : 0) | int32_t(index);
}

}  // namespace paprsek::fast

namespace paprsek {

struct FastScene::Impl {
  const Scene* scene = nullptr;
  FastOptions options;
  std::shared_ptr<const fast::Part> parts[2];  // static, moving
  std::vector<Vec3> lights;                    // where the world's lights are at this frame
  // Per light, the light buffer of the static part's spheres (none, or
  // null for a light, where it has none; moving lights have none): shadow
  // rays to that light ask it instead of walking that part.
  std::vector<std::shared_ptr<const fast::LightBuffer>> lightBuffers;
  double buildMs = 0;

  // More bounded primitives than a core's cache holds (kManyPrimitives):
  // shading then prefetches the primitives a packet hit.
  bool manyPrimitives = false;

  const fast::Primitive& primitive(int32_t id) const {
    const fast::Part& part = *parts[(id & fast::kPartBit) ? 1 : 0];
    int32_t index = id & fast::kIndexMask;
    return (id & fast::kUnboundedBit) ? part.unbounded[size_t(index)] : part.bounded[size_t(index)];
  }
};

}  // namespace paprsek
