#include "paprsek_tracers.h"

#include <limits>
#include <stdexcept>

namespace paprsek::bench {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

class FastSingle final : public TracerMode {
 public:
  FastSingle(const FastScene& scene, std::string name) : scene_(scene), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  int lanes() const override { return 1; }

  void intersect(const RayStream& s, size_t first, size_t last, float* hitT) const override {
    TraceCounters c;
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i) {
      if (s.pixel[i] < 0) continue;
      PrimHit hit;
      hit.t = s.tMax[i];
      hitT[s.pixel[i]] = scene_.intersect(s.rays[i], s.tMin[i], hit, c) ? hit.t : kInf;
    }
  }
  void occluded(const RayStream& s, size_t first, size_t last, uint8_t* out) const override {
    TraceCounters c;
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i)
      if (s.pixel[i] >= 0) out[s.pixel[i]] = scene_.occluded(s.rays[i], s.tMin[i], s.tMax[i], c);
  }

 private:
  const FastScene& scene_;
  std::string name_;
};

template <int N>
class FastPacket final : public TracerMode {
 public:
  FastPacket(const FastScene& scene, std::string name) : scene_(scene), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  int lanes() const override { return N; }

  void intersect(const RayStream& s, size_t first, size_t last, float* hitT) const override {
    TraceCounters c;
    for (size_t p = first; p < last; ++p) {
      size_t base = p * N;
      vmask<N> active = activeLanes(s, base);
      if (stdx::none_of(active)) continue;
      RayPacket<N> packet = load(s, base);
      scene_.intersect(packet, active, c);
      for (int lane = 0; lane < N; ++lane)
        if (active[lane])
          hitT[s.pixel[base + lane]] = packet.prim[lane] != kNoPrimitive ? packet.tMax[lane] : kInf;
    }
  }
  void occluded(const RayStream& s, size_t first, size_t last, uint8_t* out) const override {
    TraceCounters c;
    for (size_t p = first; p < last; ++p) {
      size_t base = p * N;
      vmask<N> active = activeLanes(s, base);
      if (stdx::none_of(active)) continue;
      vmask<N> hit = scene_.occluded(load(s, base), active, c);
      for (int lane = 0; lane < N; ++lane)
        if (active[lane]) out[s.pixel[base + lane]] = hit[lane];
    }
  }

 private:
  static vmask<N> activeLanes(const RayStream& s, size_t base) {
    bool lanes[N];
    for (int i = 0; i < N; ++i) lanes[i] = s.pixel[base + i] >= 0;
    return vmask<N>(lanes, stdx::element_aligned);
  }
  /// Structure-of-arrays from the stream's rays (the gather every caller of
  /// a packet query pays; Embree's packets pay the same).
  static RayPacket<N> load(const RayStream& s, size_t base) {
    const Ray* r = &s.rays[base];
    RayPacket<N> p;
    p.ox = vfloat<N>([&](auto i) { return r[i].origin.x; });
    p.oy = vfloat<N>([&](auto i) { return r[i].origin.y; });
    p.oz = vfloat<N>([&](auto i) { return r[i].origin.z; });
    p.dx = vfloat<N>([&](auto i) { return r[i].dir.x; });
    p.dy = vfloat<N>([&](auto i) { return r[i].dir.y; });
    p.dz = vfloat<N>([&](auto i) { return r[i].dir.z; });
    p.tMin = vfloat<N>(&s.tMin[base], stdx::element_aligned);
    p.tMax = vfloat<N>(&s.tMax[base], stdx::element_aligned);
    return p;
  }

  const FastScene& scene_;
  std::string name_;
};

class Reference final : public TracerMode {
 public:
  explicit Reference(const World& world) : world_(world) {}
  std::string name() const override { return "reference"; }
  int lanes() const override { return 1; }

  void intersect(const RayStream& s, size_t first, size_t last, float* hitT) const override {
    TraceCounters c;
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i) {
      if (s.pixel[i] < 0) continue;
      std::optional<Hit> hit = world_.intersect(s.rays[i], s.tMin[i], s.tMax[i], c);
      hitT[s.pixel[i]] = hit ? hit->t : kInf;
    }
  }
  void occluded(const RayStream& s, size_t first, size_t last, uint8_t* out) const override {
    TraceCounters c;
    for (size_t i = first * size_t(s.lanes); i < last * size_t(s.lanes); ++i)
      if (s.pixel[i] >= 0) out[s.pixel[i]] = world_.occluded(s.rays[i], s.tMin[i], s.tMax[i], c);
  }

 private:
  const World& world_;
};

}  // namespace

std::unique_ptr<TracerMode> makeFastSingle(const FastScene& scene, std::string name) {
  return std::make_unique<FastSingle>(scene, std::move(name));
}

std::unique_ptr<TracerMode> makeFastPacket(const FastScene& scene, int lanes, std::string name) {
  if (name.empty()) name = "ours x" + std::to_string(lanes);
  if (lanes == 8) return std::make_unique<FastPacket<8>>(scene, std::move(name));
  if (lanes == 16) return std::make_unique<FastPacket<16>>(scene, std::move(name));
  throw std::invalid_argument("packet width must be 8 or 16, got " + std::to_string(lanes));
}

std::unique_ptr<TracerMode> makeReference(const World& world) {
  return std::make_unique<Reference>(world);
}

}  // namespace paprsek::bench
