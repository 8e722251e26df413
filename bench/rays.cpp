#include "rays.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace paprsek::bench {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const Ray kIdleRay{{0, 0, 0}, {0, 1, 0}};

void push(RayStream& s, const Ray& ray, float tMin, float tMax, int32_t pixel) {
  s.rays.push_back(ray);
  s.tMin.push_back(tMin);
  s.tMax.push_back(tMax);
  s.pixel.push_back(pixel);
}

}  // namespace

size_t RayStream::activeCount() const {
  return size_t(std::count_if(pixel.begin(), pixel.end(), [](int32_t p) { return p >= 0; }));
}

RayStream primaryRays(const Camera& camera, int width, int height, BlockShape block) {
  RayStream s;
  s.lanes = block.lanes();
  s.pixels = width * height;
  for (int by = 0; by < height; by += block.height)
    for (int bx = 0; bx < width; bx += block.width)
      for (int y = by; y < by + block.height; ++y)
        for (int x = bx; x < bx + block.width; ++x) {
          if (x >= width || y >= height) {
            push(s, kIdleRay, 0, 0, -1);
            continue;
          }
          Ray r = camera.ray(float(x) + 0.5f, float(y) + 0.5f, width, height);
          push(s, r, 0, kInf, y * width + x);
        }
  return s;
}

RayStream shadowRays(const RayStream& primary, std::span<const float> hitT, Vec3 light,
                     float epsilon) {
  if (hitT.size() != size_t(primary.pixels)) throw std::invalid_argument("shadowRays: hitT size");
  RayStream s;
  s.lanes = primary.lanes;
  s.pixels = primary.pixels;
  for (size_t i = 0; i < primary.rays.size(); ++i) {
    int32_t p = primary.pixel[i];
    if (p < 0 || !std::isfinite(hitT[size_t(p)])) {
      push(s, kIdleRay, 0, 0, -1);
      continue;
    }
    Vec3 origin = primary.rays[i].at(hitT[size_t(p)]);
    Vec3 toLight = light - origin;
    float distance = length(toLight);
    push(s, {origin, toLight / distance}, epsilon, distance * (1 - 1e-4f), p);
  }
  return s;
}

Camera framingCamera(const Aabb& bounds, float aspect) {
  constexpr float kFovY = 40;
  const float tanHalf = std::tan(0.5f * kFovY * 3.14159265f / 180);
  Vec3 e = bounds.extent();
  // Fit the box's front face in both directions, with a 10% margin.
  float fit = std::max(0.5f * e.y / tanHalf, 0.5f * e.x / (tanHalf * aspect));
  float distance = 1.1f * fit + 0.5f * e.z;
  Vec3 eye = bounds.center() + normalize(Vec3{0, 0.3f, 1}) * distance;
  return *Camera::lookAt(eye, bounds.center(), {0, 1, 0}, kFovY);
}

Vec3 framingLight(const Aabb& bounds) {
  float radius = 0.5f * length(bounds.extent());
  return bounds.center() + Vec3{0.8f, 2.5f, 1.8f} * radius;
}

}  // namespace paprsek::bench
