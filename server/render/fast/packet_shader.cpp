#include "render/fast/packet_shader.h"

namespace paprsek {
namespace {

/// (R.V)^shininess on the shiny lanes: by squaring when they share one
/// whole shininess (every material of the thesis scenes has one), else
/// through exp2 and log2.
template <int N>
vfloat<N> highlight(const vfloat<N>& rv, const vfloat<N>& shininess, vmask<N> shiny) {
  // Each squaring doubles the rounding error: up to 256, x^n stays within
  // 2e-5 of the exact power, as powPositive does.
  constexpr float kMostSquared = 256;
  const float first = shininess[stdx::find_first_set(shiny)];
  if (first >= 1 && first <= kMostSquared && first == std::floor(first) &&
      stdx::all_of(!shiny || shininess == first))
    return powWhole<N>(rv, unsigned(first));
  return powPositive<N>(rv, shininess);
}

template <int N>
uint64_t lanes(const vmask<N>& m) {
  return uint64_t(stdx::popcount(m));
}

template <int N>
void countRays(RayKind kind, const vmask<N>& active, TraceCounters& c) {
  uint64_t n = lanes<N>(active);
  switch (kind) {
    case RayKind::Primary:
      c.primaryRays += n;
      break;
    case RayKind::Reflection:
      c.reflectionRays += n;
      break;
    case RayKind::Refraction:
      c.refractionRays += n;
      break;
  }
}

/// A fresh packet from per-lane origins and directions.
template <int N>
RayPacket<N> packetFrom(const vfloat<N>& ox, const vfloat<N>& oy, const vfloat<N>& oz,
                        const vfloat<N>& dx, const vfloat<N>& dy, const vfloat<N>& dz) {
  RayPacket<N> p;
  p.ox = ox, p.oy = oy, p.oz = oz, p.dx = dx, p.dy = dy, p.dz = dz;
  return p;
}

}  // namespace

template <int N>
ColorPacket<N> PacketShader<N>::trace(const RayPacket<N>& rays, vmask<N> active, int depth,
                                      RayKind kind) const {
  countRays<N>(kind, active, counters_);
  RayPacket<N> r = rays;
  if (!pin_ || !intersectPinned(r, active)) intersect(r, active, depth, kind);
  const vmask<N> hit = active && toFloatMask<N>(r.prim != kNoPrimitive);
  ColorPacket<N> color;
  const Color bg = world_.scene().background;
  where(!hit, color.r) = bg.x;
  where(!hit, color.g) = bg.y;
  where(!hit, color.b) = bg.z;
  if (stdx::none_of(hit)) {
    if (record_) recordHits(r, active, hit);
    if (pin_) followPin(r, active, hit);
    return color;
  }

  const int pinnedNode = pin_ ? followPin(r, active, hit) : -1;
  Surface s;  // every lane set by gather (zeroing it cost a 1.6 KB memset a packet)
  SurfacePacket<N> sp;
  gather(r, hit, s, sp);
  if (record_) recordHits(r, active, hit);
  const LocalLight local = shadeLocal(r, hit, s, pinnedNode);
  const vfloat<N> keep = 1.0f - s.kr - s.kt;
  where(hit, color.r) = (s.cr * local.diffuse.r + local.specular.r) * keep;
  where(hit, color.g) = (s.cg * local.diffuse.g + local.specular.g) * keep;
  where(hit, color.b) = (s.cb * local.diffuse.b + local.specular.b) * keep;
  ColorPacket<N> bounced;
  if (depth < settings_.maxDepth) addBounces(r, hit, s, depth, bounced);
  where(hit, color.r) = color.r + bounced.r;
  where(hit, color.g) = color.g + bounced.g;
  where(hit, color.b) = color.b + bounced.b;
  if (record_ && depth == 0) recordSplit(r, hit, sp, local, keep, bounced);
  return color;
}

template <int N>
void PacketShader<N>::intersect(RayPacket<N>& r, vmask<N> active, int depth, RayKind kind) const {
  if (primary_ && depth == 0 && kind == RayKind::Primary)
    scene_.intersectPrimary(r, active, *primary_, footprint_, counters_);
  else
    scene_.intersect(r, active, counters_);
}

template <int N>
void PacketShader<N>::gather(const RayPacket<N>& r, vmask<N> hit, Surface& s,
                             SurfacePacket<N>& sp) const {
  scene_.shadingSurfaces(r, hit, settings_.textures, sp);
  s.px = r.ox + r.dx * r.tMax, s.py = r.oy + r.dy * r.tMax, s.pz = r.oz + r.dz * r.tMax;
  // Face the normal towards the ray (the reference's facingNormal).
  const vfloat<N> dn = sp.nx * r.dx + sp.ny * r.dy + sp.nz * r.dz;
  s.entering = dn < 0;
  s.nx = sp.nx, s.ny = sp.ny, s.nz = sp.nz;
  where(dn > 0, s.nx) = -sp.nx;
  where(dn > 0, s.ny) = -sp.ny;
  where(dn > 0, s.nz) = -sp.nz;
  // Material constants, once per distinct material in the packet. The
  // first material fills every lane, so that lanes without a hit hold
  // ordinary numbers; the others replace their own lanes.
  vimask<N> remaining = toIntMask<N>(hit);
  for (bool first = true; stdx::any_of(remaining); first = false) {
    const int32_t id = sp.material[stdx::find_first_set(remaining)];
    const vimask<N> same = remaining && sp.material == id;
    remaining = remaining && !same;
    const vmask<N> lanes = toFloatMask<N>(same);
    const Material& m = world_.material(uint32_t(id));
    auto set = [&](vfloat<N>& field, float value) PAPRSEK_SIMD_INLINE_LAMBDA {
      if (first)
        field = value;
      else
        where(lanes, field) = value;
    };
    if (m.texture && settings_.textures) {
      if (first) s.cr = s.cg = s.cb = 0.0f;
      for (int lane = 0; lane < N; ++lane) {
        if (!same[lane]) continue;
        const Color c = m.surfaceColor({sp.u[lane], sp.v[lane]}, true);
        s.cr[lane] = c.x, s.cg[lane] = c.y, s.cb[lane] = c.z;
      }
    } else {
      set(s.cr, m.color.x), set(s.cg, m.color.y), set(s.cb, m.color.z);
    }
    set(s.sr, m.specularColor.x), set(s.sg, m.specularColor.y), set(s.sb, m.specularColor.z);
    set(s.ka, m.ambient), set(s.kd, m.diffuse), set(s.ks, m.specular);
    set(s.shininess, m.shininess), set(s.kr, m.reflectivity), set(s.kt, m.transparency);
    set(s.ior, m.ior);
  }
}

template <int N>
typename PacketShader<N>::LocalLight PacketShader<N>::shadeLocal(const RayPacket<N>& r,
                                                                 vmask<N> hit, const Surface& s,
                                                                 int pinnedNode) const {
  const Color amb = world_.scene().ambient;
  LocalLight out;
  ColorPacket<N>& c = out.diffuse;
  ColorPacket<N>& h = out.specular;
  c.r = amb.x * s.ka, c.g = amb.y * s.ka, c.b = amb.z * s.ka;
  for (size_t li = 0; li < world_.lights().size(); ++li) {
    const LightAt& light = world_.lights()[li];
    vfloat<N> lx = light.position.x - s.px, ly = light.position.y - s.py,
              lz = light.position.z - s.pz;
    const vfloat<N> distance = stdx::sqrt(lx * lx + ly * ly + lz * lz);
    lx /= distance, ly /= distance, lz /= distance;
    const vfloat<N> nl = s.nx * lx + s.ny * ly + s.nz * lz;
    vmask<N> lit = hit && nl > 0;  // a light behind the surface needs no shadow ray
    if (stdx::none_of(lit)) continue;
    if (pin_ && (pinnedNode < 0 || li >= size_t(kMaxPathLights))) continue;  // strayed lanes
    const uint32_t bit = 1u << (li % size_t(kMaxPathLights));
    if (settings_.shadows && pin_ && (!pin_->known || (pin_->known[pinnedNode] & bit))) {
      if (!(pin_->path->nodes[size_t(pinnedNode)].lights & bit)) continue;
    } else if (settings_.shadows) {
      counters_.shadowRays += lanes<N>(lit);
      RayPacket<N> shadow = packetFrom<N>(s.px + s.nx * kRayEpsilon, s.py + s.ny * kRayEpsilon,
                                          s.pz + s.nz * kRayEpsilon, lx, ly, lz);
      shadow.tMax = distance - kRayEpsilon;
      ShadowHints hints;
      if (settings_.lightBuffers) hints.lightIndex = int(li);
      if (settings_.shadowCache) hints.blocker = &lastBlocker_[li];
      if (settings_.shadowVolumes) {
        hints.light = &light.position;
        if (primary_ && li < primary_->clearPlanes.size())
          hints.clearPlanes = primary_->clearPlanes[li];
      }
      lit = lit && !scene_.occluded(shadow, lit, counters_, hints);
      if (stdx::none_of(lit)) continue;
    }
    if (record_) recordLit(li, lit);
    const Color rad = light.radiance;
    const vfloat<N> diffuse = s.kd * nl;
    where(lit, c.r) = c.r + rad.x * diffuse;
    where(lit, c.g) = c.g + rad.y * diffuse;
    where(lit, c.b) = c.b + rad.z * diffuse;
    // R = reflect(-l, n) = 2 (n.l) n - l; highlight (R.V)^shininess with V = -d.
    const vfloat<N> rv = -((2.0f * nl * s.nx - lx) * r.dx + (2.0f * nl * s.ny - ly) * r.dy +
                           (2.0f * nl * s.nz - lz) * r.dz);
    const vmask<N> shiny = lit && s.ks > 0 && rv > 0;
    if (stdx::none_of(shiny)) continue;
    const vfloat<N> spec = s.ks * highlight<N>(rv, s.shininess, shiny);
    where(shiny, h.r) = h.r + rad.x * s.sr * spec;
    where(shiny, h.g) = h.g + rad.y * s.sg * spec;
    where(shiny, h.b) = h.b + rad.z * s.sb * spec;
  }
  return out;
}

template <int N>
bool PacketShader<N>::intersectPinned(RayPacket<N>& r, vmask<N> active) const {
  const PacketPin<N>& p = *pin_;
  if (p.next >= p.path->count) return true;  // off the path: followPin strays these lanes
  // Where the corners' rays left the scene, so do these (PinnedPolicy).
  if (p.path->nodes[size_t(p.next)].object == kMissCode) return true;
  const int32_t prim = p.path->prims[size_t(p.next)];
  return prim != kNoPrimitive && scene_.intersectAlone(r, active, prim, counters_);
}

template <int N>
int PacketShader<N>::followPin(const RayPacket<N>& r, vmask<N> active, vmask<N> hit) const {
  PacketPin<N>& p = *pin_;
  p.strayed = p.strayed || (p.lanes && !active);  // lanes that did not take this ray
  if (p.next >= p.path->count) {
    p.strayed = p.strayed || active;
    return -1;
  }
  const int index = p.next++;
  const int32_t prim = p.path->prims[size_t(index)];
  const PathNode& node = p.path->nodes[size_t(index)];
  // Lanes on the corners' primitive hit their object; others are asked.
  const vmask<N> known = hit && toFloatMask<N>(r.prim == prim);
  if (node.object == kMissCode) {
    p.strayed = p.strayed || (active && hit);
  } else if (stdx::any_of(active && !known)) {
    for (int lane = 0; lane < N; ++lane)
      if (active[lane] && !known[lane] &&
          (!hit[lane] || scene_.objectOf(r.prim[lane]) + 1 != node.object))
        p.strayed[lane] = true;
  }
  return index;
}

template <int N>
void PacketShader<N>::recordHits(const RayPacket<N>& r, vmask<N> active, vmask<N> hit) const {
  for (int lane = 0; lane < N; ++lane)
    if (active[lane] && record_->paths[lane])
      record_->paths[lane]->hit(hit[lane] ? scene_.objectOf(r.prim[lane]) + 1 : kMissCode,
                                hit[lane] ? r.prim[lane] : kNoPrimitive);
}

template <int N>
void PacketShader<N>::recordLit(size_t light, vmask<N> lit) const {
  for (int lane = 0; lane < N; ++lane)
    if (lit[lane] && record_->paths[lane]) record_->paths[lane]->reached(light);
}

template <int N>
void PacketShader<N>::recordSplit(const RayPacket<N>& r, vmask<N> hit, const SurfacePacket<N>& sp,
                                  const LocalLight& local, const vfloat<N>& keep,
                                  const ColorPacket<N>& bounced) const {
  for (int lane = 0; lane < N; ++lane) {
    grid::Sample* sample = record_->samples[lane];
    if (!sample || !hit[lane]) continue;
    const Material& m = world_.material(uint32_t(sp.material[lane]));
    sample->texture = settings_.textures ? record_->textures->id(m) : -1;
    if (sample->texture < 0) continue;
    const float k = keep[lane];
    sample->u = sp.u[lane] * m.textureScale.x + m.textureOffset.x;
    sample->v = sp.v[lane] * m.textureScale.y + m.textureOffset.y;
    sample->modulate = {local.diffuse.r[lane] * k, local.diffuse.g[lane] * k,
                        local.diffuse.b[lane] * k};
    sample->add = {local.specular.r[lane] * k + bounced.r[lane],
                   local.specular.g[lane] * k + bounced.g[lane],
                   local.specular.b[lane] * k + bounced.b[lane]};
    const Vec3 f = record_->forward;
    sample->depth = r.tMax[lane] * (r.dx[lane] * f.x + r.dy[lane] * f.y + r.dz[lane] * f.z);
  }
}

template <int N>
void PacketShader<N>::addBounces(const RayPacket<N>& r, vmask<N> hit, const Surface& s, int depth,
                                 ColorPacket<N>& color) const {
  vfloat<N> kr = s.kr;
  const vmask<N> transparent = hit && s.kt > 0;
  if (stdx::any_of(transparent)) {
    // refractDirection, lane-wise (thesis 2.3.3).
    vfloat<N> eta = s.ior;
    where(s.entering, eta) = 1.0f / s.ior;
    const vfloat<N> c1 = -(s.nx * r.dx + s.ny * r.dy + s.nz * r.dz);
    const vfloat<N> radicand = 1.0f - eta * eta * (1.0f - c1 * c1);
    const vmask<N> total = transparent && radicand < 0;  // total internal reflection
    where(total, kr) = kr + s.kt;
    const vmask<N> through = transparent && !total;
    if (stdx::any_of(through)) {
      const vfloat<N> k = eta * c1 - stdx::sqrt(stdx::max(radicand, vfloat<N>(0.0f)));
      vfloat<N> tx = r.dx * eta + s.nx * k, ty = r.dy * eta + s.ny * k, tz = r.dz * eta + s.nz * k;
      const vfloat<N> len = stdx::sqrt(tx * tx + ty * ty + tz * tz);
      tx /= len, ty /= len, tz /= len;
      RayPacket<N> refracted = packetFrom<N>(s.px - s.nx * kRayEpsilon, s.py - s.ny * kRayEpsilon,
                                             s.pz - s.nz * kRayEpsilon, tx, ty, tz);
      color.addScaled(trace(refracted, through, depth + 1, RayKind::Refraction), s.kt, through);
    }
  }
  const vmask<N> mirror = hit && kr > 0;
  if (stdx::none_of(mirror)) return;
  const vfloat<N> dn2 = 2.0f * (r.dx * s.nx + r.dy * s.ny + r.dz * s.nz);
  RayPacket<N> reflected =
      packetFrom<N>(s.px + s.nx * kRayEpsilon, s.py + s.ny * kRayEpsilon, s.pz + s.nz * kRayEpsilon,
                    r.dx - s.nx * dn2, r.dy - s.ny * dn2, r.dz - s.nz * dn2);
  color.addScaled(trace(reflected, mirror, depth + 1, RayKind::Reflection), kr, mirror);
}

template class PacketShader<4>;
template class PacketShader<8>;
template class PacketShader<16>;

}  // namespace paprsek
