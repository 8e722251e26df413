#include "render/core/world.h"

#include "render/geometry/transformed.h"

namespace paprsek {
namespace {

/// Where a moving object "is" for its motion: the centre of its bounds,
/// or the origin for unbounded shapes.
Vec3 restPoint(const Shape& shape) {
  Aabb b = shape.bounds();
  return b.isFinite() ? b.center() : Vec3{};
}

}  // namespace

World::World(const Scene& scene, double time) : scene_(&scene), time_(time) {
  shapes_.reserve(scene.objects.size());
  offsets_.reserve(scene.objects.size());
  for (const SceneObject& o : scene.objects) {
    Vec3 offset = o.motion ? o.motion->offset(restPoint(*o.shape), time) : Vec3{};
    offsets_.push_back(offset);
    shapes_.push_back(o.motion ? transformShape(o.shape, Transform::translation(offset)) : o.shape);
  }
  lights_.reserve(scene.lights.size());
  for (const PointLight& l : scene.lights) lights_.push_back({l.positionAt(time), l.radiance()});
}

std::optional<Hit> World::intersect(const Ray& ray, float tMin, float tMax,
                                    TraceCounters& c) const {
  std::optional<Hit> nearest;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    if (auto h = shapes_[i]->intersect(ray, tMin, tMax, c)) {
      tMax = h->t;
      nearest = h;
      nearest->object = uint32_t(i);
    }
  }
  return nearest;
}

bool World::occluded(const Ray& ray, float tMin, float tMax, TraceCounters& c) const {
  for (const ShapePtr& s : shapes_)
    if (s->occluded(ray, tMin, tMax, c)) return true;
  return false;
}

}  // namespace paprsek
