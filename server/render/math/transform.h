#pragma once
// Affine transforms (rotation, scale, translation) as a 3x3 linear part plus
// an offset. Points map as p' = M p + t; directions as M d; normals as
// (M^-1)^T n.

#include <array>

#include "render/math/aabb.h"

namespace paprsek {

class Transform {
 public:
  /// The identity.
  Transform() = default;

  static Transform translation(Vec3 offset);
  static Transform scaling(Vec3 factors);
  /// Right-handed rotation by `degrees` about the unit axis.
  static Transform rotation(Vec3 axis, float degrees);

  /// this applied after `first`: (this * first)(p) = this(first(p)).
  Transform then(const Transform& next) const;
  Transform inverse() const;

  Vec3 point(Vec3 p) const;
  Vec3 direction(Vec3 d) const;
  /// The transpose of the linear part applied to n: for the inverse
  /// transform's matrix this maps object-space normals to world space.
  Vec3 transposedDirection(Vec3 n) const;
  Ray ray(const Ray& r) const { return {point(r.origin), direction(r.dir)}; }
  /// Bounds of the transformed box (the box of its 8 transformed corners).
  Aabb box(const Aabb& b) const;

  float determinant() const;
  bool isIdentity() const;
  /// True when the linear part is a rotation times a uniform scale.
  bool isSimilarity() const;
  /// The uniform scale of a similarity transform.
  float uniformScale() const;

 private:
  std::array<std::array<float, 3>, 3> m_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 t_{};
};

}  // namespace paprsek
