#pragma once
// The scene compiled for fast tracing (thesis 3.1): every bounded object
// and every mesh triangle in one acceleration structure, unbounded objects
// (planes) beside it, specialised kernels per primitive kind, and
// single-ray and packet queries for nearest and any hit.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/core/camera.h"
#include "render/core/counters.h"
#include "render/core/settings.h"
#include "render/core/world.h"
#include "render/fast/ray_packet.h"

namespace paprsek {

struct FastOptions {
  AccelKind accel = AccelKind::Bvh;
  /// Per-primitive constants worked out once at build (thesis 3.1.1):
  /// triangle edges, sphere radius squared and inverse, plane offsets.
  /// Without, the packet kernels work them out at every test.
  bool precompute = true;

  bool operator==(const FastOptions&) const = default;
};

class ThreadPool;
struct PrimaryFrame;
struct PacketFootprint;

/// Nearest hit of one ray, before surface details are worked out.
struct PrimHit {
  float t = std::numeric_limits<float>::infinity();
  int32_t prim = kNoPrimitive;
  float u = 0, v = 0;  // triangle barycentrics
};

/// Surface details of a packet's hits, lane by lane.
template <int N>
struct SurfacePacket {
  vfloat<N> nx{0.0f}, ny{0.0f}, nz{0.0f};  // unit normal, as Hit::normal
  vfloat<N> u{0.0f}, v{0.0f};              // texture coordinates, where a texture needs them
  vint<N> material{0};
};

/// What a shadow query may know beyond its rays (thesis 3.1.5).
struct ShadowHints {
  /// Shadow cache: the primitive named is tested first; it is set to the
  /// occluder found, or cleared when it blocked none of the lanes
  /// (kNoPrimitive to start).
  int32_t* blocker = nullptr;
  /// Shadow volumes: the light the rays go to, from points kRayEpsilon off
  /// their surfaces (along the normal) in the directions from those points
  /// to the light. A plane can only block a ray whose origin lies on the
  /// other side of it from the light, and a sphere one whose direction seen
  /// from the light lies in the sphere's cone from there; the others skip it.
  const Vec3* light = nullptr;
  /// Planes no ray can cross: bit k for the k-th unbounded primitive of
  /// the two parts in turn (clearPlanes() finds them); skipped.
  uint64_t clearPlanes = 0;
  /// The index among the world's lights of the light the rays go to: the
  /// static part answers from that light's buffer where it has one.
  int lightIndex = -1;
};

class FastScene {
 public:
  /// Compiles the world. With `previous` (the same scene and options at an
  /// earlier time) the static objects' structure is shared, not rebuilt:
  /// only moving objects are rebuilt each frame.
  FastScene(const World& world, const FastOptions& options, const FastScene* previous = nullptr);
  ~FastScene();
  FastScene(FastScene&&) noexcept;
  FastScene& operator=(FastScene&&) noexcept;

  /// Nearest hit with tMin < t < hit.t; updates `hit` and returns true when found.
  bool intersect(const Ray& ray, float tMin, PrimHit& hit, TraceCounters& c) const;
  /// Any hit with tMin < t < tMax.
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& c) const;

  /// Nearest hits for the active lanes (tMin < t < tMax per lane); lanes
  /// that hit get prim, u, v and a smaller tMax.
  template <int N>
  void intersect(RayPacket<N>& packet, vmask<N> active, TraceCounters& c) const;
  /// Nearest hits of the active lanes on primitive `prim` alone, when it is
  /// its object's only primitive (the adaptive grid's exact fill); returns
  /// false, testing nothing, for a mesh triangle.
  template <int N>
  bool intersectAlone(RayPacket<N>& packet, vmask<N> active, int32_t prim, TraceCounters& c) const;
  /// Prepares `frame` for primary rays of `camera` on a settings.width x
  /// settings.height image: the eye-relative terms (settings.eyeAtOrigin),
  /// the screen-space tile lists (settings.screenBounds) and, per light,
  /// the planes its shadow rays skip (clearPlanes). With `pool`,
  /// the terms of many spheres are worked out on its threads.
  void preparePrimary(const Camera& camera, const RenderSettings& settings, PrimaryFrame& frame,
                      ThreadPool* pool = nullptr) const;
  /// intersect() for primary rays from the eye `frame` was prepared for,
  /// through `footprint`; other rays go through intersect().
  template <int N>
  void intersectPrimary(RayPacket<N>& packet, vmask<N> active, const PrimaryFrame& frame,
                        const PacketFootprint& footprint, TraceCounters& c) const;
  /// Which active lanes have any hit in (tMin, tMax).
  template <int N>
  vmask<N> occluded(const RayPacket<N>& packet, vmask<N> active, TraceCounters& c,
                    ShadowHints hints = ShadowHints{}) const;

  /// The opaque planes that no shadow ray towards `light` crosses when the
  /// rays start at shading points of rays cast from `eye` (camera rays and
  /// their bounces): those with the eye and the light strictly on one side.
  /// A ray from the eye that reaches such a plane stops there, so every
  /// shading point lies on the light's side of it (thesis 3.1.5: the
  /// plane's shadow volume holds no visible point). As
  /// ShadowHints::clearPlanes; planes past the 64th are never in it.
  uint64_t clearPlanes(Vec3 eye, Vec3 light) const;

  /// The surface at a hit: normal, uv, material and object id. `tMin` is
  /// the one the hit was found with.
  Hit surface(const Ray& ray, const PrimHit& hit, float tMin = 0) const;
  /// As surface(), but leaves out the texture coordinates when shading
  /// will not sample a texture (untextured material, or textures off).
  Hit shadingSurface(const Ray& ray, const PrimHit& hit, float tMin, bool texturesOn) const;

  /// shadingSurface() for the lanes in `hit` of a packet whose tMax, prim,
  /// u and v hold its hits. Lanes on the same primitive are done together.
  template <int N>
  void shadingSurfaces(const RayPacket<N>& r, vmask<N> hit, bool texturesOn,
                       SurfacePacket<N>& out) const;

  /// Whether shadow rays to the world's light `light` (ShadowHints::lightIndex)
  /// are answered from a light buffer: in a scene of many static spheres
  /// and nothing else, for a light that does not move.
  bool lightBuffered(size_t light) const;

  /// The scene object a primitive belongs to.
  uint32_t objectOf(int32_t prim) const;

  size_t primitiveCount() const;
  const FastOptions& options() const;
  double buildMs() const;

 private:
  struct Impl;
  void buildLightBuffers(const FastScene* previous);
  bool intersectPart(int part, const Ray& ray, float tMin, PrimHit& hit, TraceCounters& c) const;
  bool occludedPart(int part, const Ray& ray, float tMin, float tMax, TraceCounters& c) const;
  template <int N>
  void intersectLanes(RayPacket<N>& r, vmask<N> active, int part, TraceCounters& c) const;
  template <int N>
  vmask<N> occludedLanes(const RayPacket<N>& r, vmask<N> active, int part, TraceCounters& c) const;
  template <int N>
  void intersectTileList(RayPacket<N>& r, vmask<N> active, const PrimaryFrame& frame,
                         const PacketFootprint& footprint, TraceCounters& c) const;

  std::unique_ptr<Impl> impl_;
};

}  // namespace paprsek
