#pragma once
// The scene as it stands at one animation time: moving objects and lights
// placed, per-frame constants computed (thesis 3.1.1). The reference
// tracer's nearest-hit and any-hit queries test every object in turn.

#include <vector>

#include "render/scene/scene.h"

namespace paprsek {

struct LightAt {
  Vec3 position;
  Color radiance;
};

class World {
 public:
  World(const Scene& scene, double time);

  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax, TraceCounters& c) const;
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& c) const;

  const Scene& scene() const { return *scene_; }
  const std::vector<LightAt>& lights() const { return lights_; }
  size_t objectCount() const { return shapes_.size(); }
  /// Object i as placed at this time (wrapped in a translation if it moves).
  const ShapePtr& placedShape(size_t i) const { return shapes_[i]; }
  /// How far object i has moved from its rest position at this time.
  Vec3 offset(size_t i) const { return offsets_[i]; }
  const Material& material(uint32_t id) const { return scene_->materials[id]; }
  double time() const { return time_; }

 private:
  const Scene* scene_;
  double time_;
  std::vector<ShapePtr> shapes_;  // index = object id
  std::vector<Vec3> offsets_;
  std::vector<LightAt> lights_;
};

}  // namespace paprsek
