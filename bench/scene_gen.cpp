#include "scene_gen.h"

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "render/scene/scene_loader.h"

namespace paprsek::bench {
namespace {

// The lattice box: a cube of this edge, its near face 9 units from the camera.
constexpr float kBoxEdge = 6;
const Vec3 kBoxLo{-3, 0, -9};
constexpr float kRadiusPerSpacing = 0.3f;  // sphere radius / lattice spacing

/// Uniform in [0, 1) from the standard's fully specified engine, so every
/// library makes the same scene (std::uniform_real_distribution is not).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

/// The first `count` of a fixed permutation of `cells` indices.
std::vector<size_t> chooseCells(size_t cells, size_t count, std::mt19937_64& rng) {
  std::vector<size_t> order(cells);
  std::iota(order.begin(), order.end(), size_t(0));
  for (size_t i = 0; i < count; ++i) std::swap(order[i], order[i + rng() % (cells - i)]);
  order.resize(count);
  return order;
}

PointLight makeLight(std::string name, Vec3 position, Color color, float intensity) {
  PointLight l;
  l.name = std::move(name), l.position = position, l.color = color, l.intensity = intensity;
  return l;
}

SceneObject makeObject(std::string name, ShapePtr shape) {
  SceneObject o;
  o.name = std::move(name), o.shape = std::move(shape);
  return o;
}

std::vector<Material> latticeMaterials() {
  std::vector<Material> m(5);
  m[0].name = "floor", m[0].color = {0.6f, 0.6f, 0.55f};
  const Color colors[] = {
      {0.85f, 0.2f, 0.15f}, {0.2f, 0.6f, 0.85f}, {0.95f, 0.75f, 0.2f}, {0.3f, 0.75f, 0.35f}};
  for (int i = 1; i < 5; ++i) {
    m[size_t(i)].name = "ball" + std::to_string(i);
    m[size_t(i)].color = colors[i - 1];
    m[size_t(i)].specular = 0.5f, m[size_t(i)].shininess = 40;
  }
  return m;
}

}  // namespace

std::shared_ptr<const Scene> loadNamedScene(const std::filesystem::path& dir,
                                            const std::string& name) {
  return std::make_shared<const Scene>(loadScene(dir / (name + ".json")));
}

Camera sceneCamera(const Scene& scene) {
  const CameraSpec& c = scene.camera;
  if (auto error = Camera::lookAtError(c.eye, c.target, c.up, c.fovY))
    throw std::runtime_error(scene.sourcePath + ": camera: " + *error);
  return *Camera::lookAt(c.eye, c.target, c.up, c.fovY);
}

std::shared_ptr<const Scene> meshScene(std::shared_ptr<const Mesh> mesh, Vec3 light,
                                       const std::string& name) {
  auto scene = std::make_shared<Scene>();
  scene->name = name;
  scene->materials.emplace_back().name = "mesh";
  scene->lights.push_back(makeLight("light", light, {1, 1, 1}, 1));
  scene->objects.push_back(makeObject(name, std::move(mesh)));
  return scene;
}

std::shared_ptr<const Scene> withLightRing(const Scene& room, int count) {
  if (count < 1) throw std::invalid_argument("withLightRing: count must be positive");
  auto scene = std::make_shared<Scene>(room);
  float total = 0;
  for (const PointLight& l : room.lights) total += l.intensity;
  const Color palette[] = {{1, 0.55f, 0.4f}, {0.4f, 0.6f, 1}, {1, 1, 0.9f}, {0.5f, 1, 0.5f}};
  scene->lights.clear();
  for (int i = 0; i < count; ++i) {
    float a = 6.2831853f * (float(i) + 0.25f) / float(count);
    Vec3 position{3.2f * std::cos(a), 5.3f, -2.5f + 3.2f * std::sin(a)};
    scene->lights.push_back(
        makeLight("ring" + std::to_string(i), position, palette[i % 4], total / float(count)));
  }
  scene->name = room.name + " with " + std::to_string(count) + " lights";
  return scene;
}

std::shared_ptr<const Scene> sphereLattice(size_t count) {
  if (count == 0) throw std::invalid_argument("sphereLattice: count must be positive");
  auto scene = std::make_shared<Scene>();
  scene->name = std::to_string(count) + " spheres";
  scene->maxDepth = 1;
  scene->materials = latticeMaterials();
  scene->lights.push_back(makeLight("sun", {4, 14, 4}, {1, 1, 1}, 1));
  scene->objects.push_back(
      makeObject("floor", std::make_shared<Plane>(Vec3{0, -0.01f, 0}, Vec3{0, 1, 0}, 0)));

  const size_t n = size_t(std::ceil(std::cbrt(double(count)) - 1e-9));  // cells per axis
  const float cell = kBoxEdge / float(n);
  const float radius = kRadiusPerSpacing * kBoxEdge / float(std::cbrt(double(count)));
  const float jitter = std::max(0.0f, 0.5f * cell - radius);
  std::mt19937_64 rng(20240601);
  for (size_t c : chooseCells(n * n * n, count, rng)) {
    Vec3 index{float(c % n), float(c / n % n), float(c / (n * n))};
    Vec3 centre = kBoxLo + (index + Vec3{0.5f}) * cell;
    for (int a = 0; a < 3; ++a) centre[a] += float(2 * unit(rng) - 1) * jitter;
    uint32_t material = uint32_t(1 + rng() % 4);
    scene->objects.push_back(makeObject("", std::make_shared<Sphere>(centre, radius, material)));
  }
  return scene;
}

Camera latticeCamera() {
  Vec3 centre = kBoxLo + Vec3{kBoxEdge / 2};
  return *Camera::lookAt({0, 7, 4}, centre, {0, 1, 0}, 55);
}

}  // namespace paprsek::bench
