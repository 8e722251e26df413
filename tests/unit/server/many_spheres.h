#pragma once
// A scene of many small spheres, for the paths FastScene takes only past
// fast::kManyPrimitives bounded primitives: a cube of spheres on a
// jittered lattice over a floor, seen from above, with one light.

#include <cmath>
#include <memory>
#include <random>

#include "render/geometry/primitives.h"
#include "render/scene/scene.h"

namespace paprsek::test {

inline Scene manySpheres(int count) {
  Scene scene;
  scene.name = "many spheres";
  scene.materials.resize(2);
  scene.materials[1].specular = 0.5f, scene.materials[1].shininess = 40;
  scene.camera = {{0, 7, 4}, {0, 3, -6}, {0, 1, 0}, 55};
  PointLight light;
  light.name = "sun", light.position = {4, 14, 4};
  scene.lights.push_back(light);
  SceneObject floor;
  floor.shape = std::make_shared<Plane>(Vec3{0, -0.01f, 0}, Vec3{0, 1, 0}, 0);
  scene.objects.push_back(floor);
  const int n = int(std::ceil(std::cbrt(double(count))));  // cells per axis
  const float edge = 6, cell = edge / float(n), radius = 0.3f * cell;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-0.5f * cell + radius, 0.5f * cell - radius);
  for (int i = 0; i < count; ++i) {
    const Vec3 index{float(i % n), float(i / n % n), float(i / (n * n))};
    const Vec3 centre =
        Vec3{-3, 0, -9} + (index + Vec3{0.5f}) * cell + Vec3{jitter(rng), jitter(rng), jitter(rng)};
    SceneObject o;
    o.shape = std::make_shared<Sphere>(centre, radius, 1);
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

}  // namespace paprsek::test
