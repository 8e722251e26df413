#include "render/fast/fast_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/accel/bvh_traverse.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/kernels.h"

namespace paprsek {
namespace {

using fast::Kind;
using fast::Part;
using fast::Primitive;

/// Splits one scene object into primitives: spheres, planes and triangles
/// get specialised kernels, everything else is a generic primitive that
/// calls its shape.
void addObject(const World& world, size_t object, bool precompute, Part& part) {
  const Shape* rest = world.scene().objects[object].shape.get();
  const Vec3 o = world.offset(object);
  auto make = [&](Kind kind, const Shape* shape, uint32_t material, Vec3 a, Vec3 b, Vec3 c,
                  uint32_t element = 0) {
    return Primitive{kind,
                     uint32_t(object),
                     element,
                     shape,
                     o,
                     a,
                     b,
                     c,
                     material,
                     world.material(material).texture != nullptr,
                     world.material(material).transparency > 0};
  };
  if (auto* s = dynamic_cast<const Sphere*>(rest)) {
    const float r = s->radius();
    const Vec3 b = precompute ? Vec3{r, 1 / std::fabs(r), r * r} : Vec3{r, 0, 0};
    part.bounded.push_back(make(Kind::Sphere, s, s->material(), s->center() + o, b, {}));
  } else if (auto* p = dynamic_cast<const Plane*>(rest)) {
    const Vec3 point = p->point() + o, n = p->normal();
    const Vec3 offset{precompute ? dot(point, n) : 0, 0, 0};
    part.unbounded.push_back(make(Kind::Plane, p, p->material(), point, n, offset));
  } else if (auto* t = dynamic_cast<const Triangle*>(rest)) {
    const auto& v = t->vertices();
    part.bounded.push_back(make(Kind::Triangle, t, t->material(), v[0] + o, v[1] + o, v[2] + o));
  } else if (auto* m = dynamic_cast<const Mesh*>(rest)) {
    const MeshData& d = m->data();
    for (uint32_t i = 0; i < d.triangles.size(); ++i) {
      const auto& tri = d.triangles[i];
      part.bounded.push_back(make(Kind::MeshTriangle, m, m->material(), d.positions[tri[0]] + o,
                                  d.positions[tri[1]] + o, d.positions[tri[2]] + o, i));
    }
  } else {
    const Shape* placed = world.placedShape(object).get();
    Primitive g{Kind::Generic, uint32_t(object), 0, placed, o, {}, {}, {}, 0, true};
    (placed->bounds().isFinite() ? part.bounded : part.unbounded).push_back(g);
  }
}

/// The packet kernels' forms of the spheres and triangles (PackedPrimitive).
void packPrimitives(Part& part) {
  using fast::PackedPrimitive;
  const bool pre = part.precomputed;
  part.packed.resize(part.bounded.size());
  for (size_t i = 0; i < part.bounded.size(); ++i) {
    const Primitive& p = part.bounded[i];
    if (p.kind == Kind::Triangle || p.kind == Kind::MeshTriangle) {
      part.packed[i] = pre ? PackedPrimitive{p.a, p.b - p.a, p.c - p.a, PackedPrimitive::Triangle}
                           : PackedPrimitive{p.a, p.b, p.c, PackedPrimitive::Triangle};
    } else if (p.kind == Kind::Sphere) {
      const float r = p.b.x;
      const uint32_t slot = uint32_t(part.spheres.size());
      part.packed[i] = {p.a, {r, pre ? r * r : 0, 0}, {}, PackedPrimitive::Sphere, slot};
      part.spheres.push_back(uint32_t(i));
    }
  }
}

/// The spheres of a part of spheres only, as columns (their radii squared).
fast::SphereColumns sphereColumns(std::span<const fast::PackedPrimitive> packed) {
  fast::SphereColumns s;
  s.resize(packed.size());
  for (size_t i = 0; i < packed.size(); ++i) {
    s.x[i] = packed[i].a.x, s.y[i] = packed[i].a.y, s.z[i] = packed[i].a.z;
    s.r2[i] = packed[i].e1.y;
  }
  return s;
}

/// Whether the part's spheres get columns (sphereColumns): many spheres
/// and nothing else, their terms precomputed.
bool keepsColumns(const Part& part) {
  return part.precomputed && part.bounded.size() > fast::kManyPrimitives &&
         std::all_of(part.bounded.begin(), part.bounded.end(),
                     [](const Primitive& p) { return p.kind == Kind::Sphere; });
}

/// How the part's BVH is built: its largest leaves, and the splits tried.
/// `columns`: the part keeps its spheres as columns (keepsColumns).
BvhOptions bvhOptions(const Part& part, bool columns) {
  BvhOptions options;
  if (columns) {
    // A ray reaching a leaf of spheres in columns tests sixteen at a time:
    // a larger leaf costs it little, a deeper tree a wait on memory per
    // level. paprsek-bench --section objects, a million spheres on 2
    // threads: the image's rays 16.2 ms with leaves of 8, 13.3 ms with 48
    // (and sixteen spheres a chunk instead of eight); leaves of 4 to 32
    // slower. Twice the bins (the builder's most) place those leaves
    // better: the renderer's frame 13.0 to 12.7 ms (six rounds in turn).
    options.maxLeafSize = 48;
    options.bins = 32;
    return options;
  }
  // A part whose packed primitives outgrow the caches (40 bytes each) waits
  // on memory for every level it walks: leaves of up to eight make its tree
  // shallower. paprsek-bench --section mesh: the generated 1M-triangle
  // mesh's primary and shadow rays 0.77-0.79x Embree's packets with leaves
  // of 4, 0.83-0.84x with 8; the 70k-triangle bunny's shadow rays slower
  // with 8 (0.82x to 0.75x), so smaller parts keep 4.
  constexpr size_t kLargePart = size_t(1) << 17;
  if (part.bounded.size() > kLargePart) options.maxLeafSize = 8;
  return options;
}

/// The BVH, with the primitives moved into its leaf order and spheres and
/// triangles packed for the packet kernels.
void buildBvh(Part& part, std::span<const Aabb> boxes) {
  const bool columns = keepsColumns(part);
  part.bvh = Bvh::build(boxes, bvhOptions(part, columns));
  // In place, cycle by cycle: bounded[slot] = old bounded[order[slot]]
  // (a second array of a million primitives costs more in page faults).
  const std::span<const uint32_t> order = part.bvh.order();
  std::vector<bool> placed(order.size(), false);
  for (size_t start = 0; start < order.size(); ++start) {
    if (placed[start]) continue;
    const Primitive first = part.bounded[start];
    size_t slot = start;
    for (;;) {
      placed[slot] = true;
      const size_t from = order[slot];
      if (from == start) break;
      part.bounded[slot] = part.bounded[from];
      slot = from;
    }
    part.bounded[slot] = first;
  }
  part.bvh.renumberInLeafOrder();
  part.wide = WideBvh::collapse(part.bvh);
  packPrimitives(part);
  part.allSpheres = part.spheres.size() == part.packed.size();
  if (columns) part.columns = sphereColumns(part.packed);
  part.testWhole = part.packed.size() <= fast::kTestWholeLimit &&
                   std::all_of(part.packed.begin(), part.packed.end(), [](const auto& p) {
                     return p.kind != fast::PackedPrimitive::Other;
                   });
}

std::shared_ptr<const Part> buildPart(const World& world, bool moving, const FastOptions& options) {
  auto part = std::make_shared<Part>();
  size_t count = 0;  // reserved up front: a large mesh would otherwise be copied ~20 times
  for (size_t i = 0; i < world.objectCount(); ++i) {
    if (world.scene().objects[i].motion.has_value() != moving) continue;
    const auto* mesh = dynamic_cast<const Mesh*>(world.scene().objects[i].shape.get());
    count += mesh ? mesh->data().triangles.size() : 1;
  }
  part->bounded.reserve(count);
  for (size_t i = 0; i < world.objectCount(); ++i)
    if (world.scene().objects[i].motion.has_value() == moving)
      addObject(world, i, options.precompute, *part);
  std::vector<Aabb> boxes;
  boxes.reserve(part->bounded.size());
  for (const Primitive& p : part->bounded) boxes.push_back(fast::primitiveBounds(p));
  part->accel = options.accel;
  part->precomputed = options.precompute;
  if (options.accel == AccelKind::KdTree)
    part->kd = KdTree::build(boxes);
  else
    buildBvh(*part, boxes);
  return part;
}

}  // namespace

namespace fast {

Aabb primitiveBounds(const Primitive& p) {
  switch (p.kind) {
    case Kind::Sphere: {
      Vec3 r{std::fabs(p.b.x)};
      return {p.a - r, p.a + r};
    }
    case Kind::Triangle:
    case Kind::MeshTriangle: {
      Aabb b;
      b.extend(p.a), b.extend(p.b), b.extend(p.c);
      return b;
    }
    default:
      return p.shape->bounds();
  }
}

}  // namespace fast

FastScene::FastScene(const World& world, const FastOptions& options, const FastScene* previous)
    : impl_(std::make_unique<Impl>()) {
  auto start = std::chrono::steady_clock::now();
  bool reuse =
      previous && previous->impl_->scene == &world.scene() && previous->impl_->options == options;
  impl_->scene = &world.scene();
  impl_->options = options;
  impl_->parts[0] = reuse ? previous->impl_->parts[0] : buildPart(world, false, options);
  impl_->parts[1] = buildPart(world, true, options);
  impl_->manyPrimitives =
      impl_->parts[0]->bounded.size() + impl_->parts[1]->bounded.size() > fast::kManyPrimitives;
  for (const LightAt& light : world.lights()) impl_->lights.push_back(light.position);
  buildLightBuffers(reuse ? previous : nullptr);
  impl_->buildMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void FastScene::buildLightBuffers(const FastScene* previous) {
  const Part& part = *impl_->parts[0];
  if (!part.allSpheres || part.bounded.size() < fast::kLightBufferMinSpheres) return;
  std::vector<fast::LightBuffer::Sphere> spheres;
  for (size_t li = 0; li < impl_->lights.size(); ++li) {
    const Vec3 light = impl_->lights[li];
    std::shared_ptr<const fast::LightBuffer> buffer;
    // The static part is shared with the previous frame: so is the buffer
    // of a light that has not moved. A moving light has none: it would be
    // built again every frame.
    if (previous && li < previous->impl_->lightBuffers.size() &&
        previous->impl_->lights[li] == light)
      buffer = previous->impl_->lightBuffers[li];
    if (!buffer && !impl_->scene->lights[li].motion) {
      if (spheres.empty())
        for (const Primitive& p : part.bounded) spheres.push_back({p.a.x, p.a.y, p.a.z, p.b.x});
      buffer = fast::LightBuffer::build(spheres, light);
    }
    impl_->lightBuffers.push_back(std::move(buffer));
  }
}

bool FastScene::lightBuffered(size_t light) const {
  return light < impl_->lightBuffers.size() && impl_->lightBuffers[light];
}

FastScene::~FastScene() = default;
FastScene::FastScene(FastScene&&) noexcept = default;
FastScene& FastScene::operator=(FastScene&&) noexcept = default;

size_t FastScene::primitiveCount() const {
  size_t n = 0;
  for (const auto& p : impl_->parts) n += p->bounded.size() + p->unbounded.size();
  return n;
}

double FastScene::buildMs() const { return impl_->buildMs; }
const FastOptions& FastScene::options() const { return impl_->options; }

Hit FastScene::shadingSurface(const Ray& ray, const PrimHit& hit, float tMin,
                              bool texturesOn) const {
  const Primitive& p = impl_->primitive(hit.prim);
  if (texturesOn && p.textured) return surface(ray, hit, tMin);
  // Untextured spheres and planes: the normal is all shading needs.
  if (p.kind == Kind::Sphere)
    return {hit.t, normalize(ray.at(hit.t) - p.a), {}, p.material, p.object};
  if (p.kind == Kind::Plane) return {hit.t, p.b, {}, p.material, p.object};
  return surface(ray, hit, tMin);
}

Hit FastScene::surface(const Ray& ray, const PrimHit& hit, float tMin) const {
  const Primitive& p = impl_->primitive(hit.prim);
  const Ray atRest{ray.origin - p.offset, ray.dir};
  Hit h;
  switch (p.kind) {
    case Kind::Sphere:
      h = static_cast<const Sphere*>(p.shape)->surfaceAt(atRest, hit.t);
      break;
    case Kind::Plane:
      h = static_cast<const Plane*>(p.shape)->surfaceAt(atRest, hit.t);
      break;
    case Kind::Triangle:
      h = static_cast<const Triangle*>(p.shape)->surfaceAt(hit.t, hit.u, hit.v);
      break;
    case Kind::MeshTriangle:
      h = static_cast<const Mesh*>(p.shape)->surfaceAt(p.element, hit.t, hit.u, hit.v);
      break;
    case Kind::Generic: {
      // Run the shape again with the window closed just past its hit: the
      // same computation finds the same nearest hit, now with its details.
      TraceCounters ignored;
      float justPast = std::nextafter(hit.t, std::numeric_limits<float>::infinity());
      h = p.shape->intersect(ray, tMin, justPast, ignored)
              .value_or(Hit{hit.t, {0, 0, 1}, {}, 0, 0});
      break;
    }
  }
  h.object = p.object;
  return h;
}

}  // namespace paprsek
