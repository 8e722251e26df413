#pragma once
// Whitted shading of a whole packet on SIMD lanes: the reference tracer's
// formulas (render/core/tracer_impl.h) lane by lane, with the per-lane
// surface look-ups (normals, materials, textures) gathered in between.

#include <boost/container/small_vector.hpp>

#include "render/core/tracer.h"
#include "render/fast/fast_scene.h"
#include "render/fast/packet_record.h"
#include "render/fast/primary_frame.h"
#include "render/simd/math.h"

namespace paprsek {

template <int N>
struct ColorPacket {
  vfloat<N> r{0.0f}, g{0.0f}, b{0.0f};

  void addScaled(const ColorPacket& o, const vfloat<N>& w, const vmask<N>& lanes) {
    where(lanes, r) = r + o.r * w;
    where(lanes, g) = g + o.g * w;
    where(lanes, b) = b + o.b * w;
  }
};

template <int N>
class PacketShader {
 public:
  PacketShader(const FastScene& scene, const World& world, const RenderSettings& settings,
               TraceCounters& counters)
      : scene_(scene),
        world_(world),
        settings_(settings),
        counters_(counters),
        lastBlocker_(world.lights().size(), kNoPrimitive) {}

  /// Colours seen along the active lanes' rays after `depth` bounces.
  ColorPacket<N> trace(const RayPacket<N>& rays, vmask<N> active, int depth, RayKind kind) const;

  /// Records what the lanes see from now on (the adaptive grid's samples);
  /// null stops recording.
  void record(const PacketRecord<N>* record) { record_ = record; }
  /// Pins the lanes to one path (the exact fill); null traces normally.
  void pin(PacketPin<N>* pin) { pin_ = pin; }
  /// This frame's terms from the eye (null: primary rays as any other, and
  /// shadow rays skip no plane).
  void primary(const PrimaryFrame* frame) { primary_ = frame; }
  /// Where the next primary packets pass (their render tile).
  void footprint(const PacketFootprint& f) { footprint_ = f; }

 private:
  /// What shading needs at each lane's hit, gathered from the scene.
  struct Surface {
    vfloat<N> px, py, pz;  // hit point
    vfloat<N> nx, ny, nz;  // unit normal facing the ray
    vfloat<N> cr, cg, cb;  // surface colour (texture or material colour)
    vfloat<N> sr, sg, sb;  // specular colour
    vfloat<N> ka, kd, ks, shininess, kr, kt, ior;
    vmask<N> entering;  // the ray enters the surface's solid
  };

  /// The local Phong terms, split so that local = surface * diffuse + specular.
  struct LocalLight {
    ColorPacket<N> diffuse, specular;
  };

  void gather(const RayPacket<N>& r, vmask<N> hit, Surface& s, SurfacePacket<N>& sp) const;
  /// `pinnedNode`: with a pin, the path node these hits are (-1: none).
  LocalLight shadeLocal(const RayPacket<N>& r, vmask<N> hit, const Surface& s,
                        int pinnedNode) const;
  /// Checks the lanes' hits against the pinned path's next node; returns
  /// that node (-1: the path has no more).
  int followPin(const RayPacket<N>& r, vmask<N> active, vmask<N> hit) const;
  /// With a pin, the lanes' hits on the object the path's next node saw
  /// alone; false when the whole scene must be asked.
  bool intersectPinned(RayPacket<N>& r, vmask<N> active) const;
  void intersect(RayPacket<N>& r, vmask<N> active, int depth, RayKind kind) const;
  void recordHits(const RayPacket<N>& r, vmask<N> active, vmask<N> hit) const;
  void recordLit(size_t light, vmask<N> lit) const;
  void recordSplit(const RayPacket<N>& r, vmask<N> hit, const SurfacePacket<N>& sp,
                   const LocalLight& local, const vfloat<N>& keep,
                   const ColorPacket<N>& bounced) const;
  void addBounces(const RayPacket<N>& r, vmask<N> hit, const Surface& s, int depth,
                  ColorPacket<N>& color) const;

  const FastScene& scene_;
  const World& world_;
  const RenderSettings& settings_;
  TraceCounters& counters_;
  /// The shadow cache: per light, the primitive that last blocked one of
  /// its shadow rays in this tile.
  mutable boost::container::small_vector<int32_t, 8> lastBlocker_;
  const PacketRecord<N>* record_ = nullptr;
  PacketPin<N>* pin_ = nullptr;
  const PrimaryFrame* primary_ = nullptr;
  PacketFootprint footprint_;
};

}  // namespace paprsek
