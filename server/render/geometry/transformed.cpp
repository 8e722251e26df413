#include "render/geometry/transformed.h"

#include <stdexcept>

namespace paprsek {
namespace {

/// What both wrappers share: the child, both directions of the transform,
/// and the ray and normal mappings.
class Placement {
 public:
  Placement(ShapePtr child, const Transform& objectToWorld)
      : child_(std::move(child)), toWorld_(objectToWorld), toObject_(objectToWorld.inverse()) {}

  const ShapePtr& child() const { return child_; }
  const Transform& toWorld() const { return toWorld_; }

 protected:
  /// The ray in object space; the direction keeps its scale so t carries over.
  Ray toObject(const Ray& ray) const { return toObject_.ray(ray); }
  /// Normals by the inverse transpose.
  Vec3 normalToWorld(Vec3 n) const { return normalize(toObject_.transposedDirection(n)); }
  std::optional<Hit> hitToWorld(std::optional<Hit> hit) const {
    if (hit) hit->normal = normalToWorld(hit->normal);
    return hit;
  }
  Aabb boundsToWorld(const Aabb& b) const {
    // Rotating an infinite box would make NaNs of inf * 0.
    return b.empty() || b.isFinite() ? toWorld_.box(b) : Aabb::infinite();
  }

 private:
  ShapePtr child_;
  Transform toWorld_, toObject_;
};

/// A transformed shape: forwards the queries with the ray in object space.
template <class Base>
class Transformed : public Base, public Placement {
 public:
  using Placement::Placement;

  std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax,
                               TraceCounters& counters) const override {
    return hitToWorld(child()->intersect(toObject(ray), tMin, tMax, counters));
  }
  bool occluded(const Ray& ray, float tMin, float tMax, TraceCounters& counters) const override {
    return child()->occluded(toObject(ray), tMin, tMax, counters);
  }
  Aabb bounds() const override { return boundsToWorld(child()->bounds()); }
  // An affine map keeps a plane a plane and its coordinates affine.
  bool planarMapping() const override { return child()->planarMapping(); }
};

using TransformedShape = Transformed<Shape>;

/// Keeps a solid child a solid, so CSG can still combine it.
class TransformedSolid final : public Transformed<Solid> {
 public:
  TransformedSolid(ShapePtr child, const Transform& objectToWorld)
      : Transformed<Solid>(std::move(child), objectToWorld), solid_(this->child()->asSolid()) {}

  void spans(const Ray& ray, SpanList& out, TraceCounters& counters) const override {
    const size_t first = out.size();
    solid_->spans(toObject(ray), out, counters);
    for (size_t i = first; i < out.size(); ++i) {
      out[i].enter.normal = normalToWorld(out[i].enter.normal);
      out[i].exit.normal = normalToWorld(out[i].exit.normal);
    }
  }

 private:
  const Solid* solid_;
};

}  // namespace

ShapePtr transformShape(ShapePtr shape, const Transform& objectToWorld) {
  if (!shape) throw std::invalid_argument("transformShape: no shape");
  if (objectToWorld.isIdentity()) return shape;
  Transform total = objectToWorld;
  if (const Placement* inner = dynamic_cast<const Placement*>(shape.get())) {
    total = inner->toWorld().then(objectToWorld);
    shape = inner->child();
    if (total.isIdentity()) return shape;
  }
  const float det = total.determinant();
  if (!(std::isfinite(det) && det != 0))
    throw std::invalid_argument("transformShape: the transform is singular");
  if (shape->asSolid()) return std::make_shared<TransformedSolid>(std::move(shape), total);
  return std::make_shared<TransformedShape>(std::move(shape), total);
}

}  // namespace paprsek
