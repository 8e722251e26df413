// FastScene's per-frame preparation of primary rays (PrimaryFrame): the
// objects relative to the eye and the screen-space tile lists.

#include <algorithm>

#include "render/core/thread_pool.h"
#include "render/core/tile.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/primary_frame.h"

namespace paprsek {
namespace {

using fast::Part;

// A part with more bounded primitives than this keeps its BVH for primary
// rays (a mesh, a large scene). Projecting and listing every primitive
// again at each camera move costs about as much as it saves at 10,000
// spheres and more than it saves at 30,000 (the objects bench, 640x480),
// while at a few thousand the lists still win by a tenth or more.
constexpr size_t kListedLimit = 4096;

// Spheres per task when their eye-relative terms are shared out over a
// pool: below a few tasks' worth the threads cost more than they save.
constexpr size_t kSpheresPerTask = 1 << 15;

/// The eye-relative terms of a part's spheres and planes (the spheres' on
/// `pool`, when given and they are many). A part with sphere columns gets
/// its spheres' terms from them at each test instead: among that many
/// spheres, most are tested by no packet in a frame, and a pass over them
/// all costs more than it saves (a million take about 3 ms).
void prepareEye(const Part& part, Vec3 eye, std::vector<fast::EyeSphere>& spheres,
                std::vector<float>& sides, ThreadPool* pool) {
  spheres.resize(part.columns.empty() ? part.spheres.size() : 0);
  auto range = [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const fast::PackedPrimitive& p = part.packed[part.spheres[k]];
      spheres[k] = fast::eyeSphere(p.a, p.e1.x, eye);
    }
  };
  const size_t tasks = (spheres.size() + kSpheresPerTask - 1) / kSpheresPerTask;
  if (pool && tasks > 2)
    pool->parallelFor(tasks, [&](size_t t) {
      range(t * kSpheresPerTask, std::min(spheres.size(), (t + 1) * kSpheresPerTask));
    });
  else
    range(0, spheres.size());
  sides.resize(part.unbounded.size());
  for (size_t i = 0; i < part.unbounded.size(); ++i) {
    const fast::Primitive& p = part.unbounded[i];
    sides[i] = p.kind == fast::Kind::Plane ? dot(p.a - eye, p.b) : 0;
  }
}

/// A part's primitives into the tile lists: the unbounded ones always, the
/// bounded ones (and their boxes) when the part is listed.
void addToTiles(const Part& part, int pi, bool listed, PrimaryFrame& f) {
  for (size_t i = 0; i < part.unbounded.size(); ++i) {
    const fast::Primitive& p = part.unbounded[i];
    const int32_t id = fast::primitiveId(pi, true, i);
    if (p.kind == fast::Kind::Plane)
      f.tiles.addPlane(p.a, p.b, id);
    else
      f.tiles.addEverywhere(id);
  }
  std::vector<Aabb>& boxes = f.boxes[pi];
  boxes.clear();
  if (!listed) return;
  boxes.resize(part.bounded.size());
  for (size_t i = 0; i < part.bounded.size(); ++i) {
    boxes[i] = fast::primitiveBounds(part.bounded[i]);
    f.tiles.addBox(boxes[i], fast::primitiveId(pi, false, i));
  }
}

}  // namespace

void FastScene::preparePrimary(const Camera& camera, const RenderSettings& s, PrimaryFrame& f,
                               ThreadPool* pool) const {
  f.eye = camera.eye();
  f.eyeRelative = s.eyeAtOrigin;
  f.screenBounds = s.screenBounds;
  f.clearPlanes.clear();
  for (Vec3 light : impl_->lights) f.clearPlanes.push_back(clearPlanes(f.eye, light));
  for (int pi = 0; pi < 2; ++pi) {
    const Part& part = *impl_->parts[pi];
    f.spheres[pi].clear(), f.planeSides[pi].clear();
    if (f.eyeRelative && part.precomputed)
      prepareEye(part, f.eye, f.spheres[pi], f.planeSides[pi], pool);
    f.listed[pi] =
        f.screenBounds && part.accel == AccelKind::Bvh && part.bounded.size() <= kListedLimit;
  }
  if (!f.screenBounds) return;
  f.tiles.begin(camera, s.width, s.height, kTileSize);
  for (int pi = 0; pi < 2; ++pi) addToTiles(*impl_->parts[pi], pi, f.listed[pi], f);
  f.tiles.finish();
}

}  // namespace paprsek
