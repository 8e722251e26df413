#include "mesh_gen.h"

#include <algorithm>
#include <cmath>

namespace paprsek::bench {
namespace {

constexpr double kTwoPi = 6.283185307179586;

/// The knot's centre line at parameter u in [0, 2 pi): it winds p = 2
/// times around the axis and q = 3 times through the hole.
Vec3 knotPoint(double u) {
  constexpr double p = 2, q = 3;
  double r = 0.5 * (2 + std::cos(q * u));
  return Vec3{float(r * std::cos(p * u)), float(r * std::sin(p * u)), float(0.5 * std::sin(q * u))};
}

/// Tube radius: a groove pattern spiralling along the knot (integer
/// frequencies, so it closes).
double tubeRadius(double u, double v) {
  return 0.22 * (1 + 0.18 * std::sin(3 * v + 40 * u) * std::cos(90 * u));
}

}  // namespace

MeshData rippledTorusKnot(size_t minTriangles) {
  // Segments around the tube (ring) and along the knot (path), path = 8 x ring:
  // 2 * ring * path triangles.
  size_t ring = std::max<size_t>(8, size_t(std::ceil(std::sqrt(double(minTriangles) / 16))));
  size_t path = std::max<size_t>(8, (minTriangles + 2 * ring - 1) / (2 * ring));
  MeshData mesh;
  mesh.positions.reserve(ring * path);
  for (size_t i = 0; i < path; ++i) {
    double u = kTwoPi * double(i) / double(path);
    Vec3 a = knotPoint(u), b = knotPoint(u + 1e-3);
    Vec3 tangent = normalize(b - a);
    Vec3 binormal = normalize(cross(tangent, a + b));
    Vec3 normal = cross(binormal, tangent);
    for (size_t j = 0; j < ring; ++j) {
      double v = kTwoPi * double(j) / double(ring);
      float r = float(tubeRadius(u, v));
      Vec3 offset = normal * float(std::cos(v)) + binormal * float(std::sin(v));
      mesh.positions.push_back(a + offset * r);
    }
  }
  mesh.triangles.reserve(2 * ring * path);
  auto index = [&](size_t i, size_t j) { return uint32_t((i % path) * ring + j % ring); };
  for (size_t i = 0; i < path; ++i)
    for (size_t j = 0; j < ring; ++j) {
      uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  return mesh;
}

}  // namespace paprsek::bench
