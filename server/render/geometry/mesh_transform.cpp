#include <stdexcept>
#include <utility>

#include "render/geometry/mesh.h"

namespace paprsek {

void transformMesh(MeshData& mesh, const Transform& objectToWorld) {
  if (objectToWorld.isIdentity()) return;
  const float det = objectToWorld.determinant();
  if (!(std::isfinite(det) && det != 0))
    throw std::invalid_argument("transformMesh: the transform is singular");
  const Transform inverse = objectToWorld.inverse();
  for (Vec3& p : mesh.positions) p = objectToWorld.point(p);
  for (Vec3& n : mesh.normals) {
    const Vec3 m = inverse.transposedDirection(n);
    const float len = length(m);
    n = len > 0 ? m / len : m;  // a zero normal stays zero (the mesh then uses the face's)
  }
  // A mirroring transform turns the winding over; swap it back so the
  // geometric normals keep agreeing with the vertex normals.
  if (det < 0)
    for (auto& tri : mesh.triangles) std::swap(tri[1], tri[2]);
}

}  // namespace paprsek
