#pragma once
// Tracing policies (core/tracer_impl.h) of the adaptive grid:
// - RecordingPolicy traces a grid sample normally and records its path
//   and the lighting split of its first hit;
// - PinnedPolicy traces a pixel of a uniform cell against the one object
//   its corners saw at each node of the ray tree, taking the lights that
//   reach it from the corners (thesis 3.2.1, exact fill), and notes when
//   the pixel's rays do not follow that path, so the caller traces it fully.

#include <limits>

#include "grid/grid_frame.h"
#include "render/core/tracer_impl.h"
#include "render/subsample/sample_path.h"
#include "render/subsample/texture_table.h"

namespace paprsek::detail {

inline grid::Rgb toRgb(Color c) { return {c.x, c.y, c.z}; }

template <class Queries>
struct RecordingPolicy {
  QueryPolicy<Queries> queries;
  const World& world;
  const TextureTable& textures;
  const RenderSettings& settings;
  SamplePath& path;
  grid::Sample& sample;
  Vec3 forward;    // the camera's axis, along which depth is measured
  Vec3 primary{};  // the primary ray's direction

  std::optional<Hit> nearest(const Ray& ray, TraceCounters& c) {
    if (path.count == 0) primary = ray.dir;
    std::optional<Hit> hit = queries.nearest(ray, c);
    path.hit(hit ? hit->object + 1 : kMissCode);
    return hit;
  }
  bool visible(size_t light, const Ray& shadow, float distance, TraceCounters& c) {
    bool v = queries.visible(light, shadow, distance, c);
    if (v) path.reached(light);
    return v;
  }
  void miss() {}
  void shaded(int depth, const Hit& hit, Color, const LocalLight& local, float weight,
              Color bounced) {
    if (depth != 0) return;
    const Material& m = world.material(hit.material);
    sample.texture = settings.textures ? textures.id(m) : -1;
    if (sample.texture < 0) return;
    sample.u = hit.uv.x * m.textureScale.x + m.textureOffset.x;
    sample.v = hit.uv.y * m.textureScale.y + m.textureOffset.y;
    sample.modulate = toRgb(local.diffuse * weight);
    sample.add = toRgb(local.specular * weight + bounced);
    sample.depth = hit.t * dot(primary, forward);
  }
};

struct PinnedPolicy {
  const World& world;
  const SamplePath& path;
  int next = 0;          // the path node the next ray should meet
  bool strayed = false;  // a ray left the path: the result is not exact

  std::optional<Hit> nearest(const Ray& ray, TraceCounters& c) {
    if (next >= path.count) {
      strayed = true;
      return std::nullopt;
    }
    const uint32_t code = path.nodes[size_t(next++)].object;
    if (code == kMissCode) return std::nullopt;
    std::optional<Hit> hit =
        world.placedShape(code - 1)->intersect(ray, 0, std::numeric_limits<float>::infinity(), c);
    if (!hit)
      strayed = true;
    else
      hit->object = code - 1;
    return hit;
  }
  bool visible(size_t light, const Ray&, float, TraceCounters&) const {
    return (path.nodes[size_t(next - 1)].lights >> light) & 1u;
  }
  void miss() {}
  void shaded(int, const Hit&, Color, const LocalLight&, float, Color) {}
  bool followedPath() const { return !strayed && next == path.count; }
};

}  // namespace paprsek::detail
