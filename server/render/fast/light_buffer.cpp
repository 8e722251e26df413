#include "render/fast/light_buffer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "render/math/aabb.h"

namespace paprsek::fast {
namespace {

// Spheres nearer the light than this go everywhere: the directions of a
// ray near the light, seen from it, spread by up to its lateral slack over
// the distance.
constexpr float kNearLimit = 64 * LightBuffer::kSlack;
// Face coordinates are worked out in float: a ray's and a box's rounding.
constexpr float kRounding = 1e-5f;
constexpr int kMaxResolution = 2048;
// Entries beyond this many per sphere: the spheres are large as seen from
// the light, and the buffer would cost more than the walk it saves.
constexpr size_t kMaxEntriesPerSphere = 24;
// Spheres near the light beyond this many: every ray would test them all.
constexpr size_t kMaxEverywhere = 32;
constexpr size_t kResolutionSamples = 4096;

/// The distance from 0 to the interval [lo, hi].
float gap(float lo, float hi) { return lo > 0 ? lo : (hi < 0 ? -hi : 0); }

struct Direction {
  int face;
  float s, t;  // on the face, each in [-1, 1]
};

/// The cube face of `d` (its largest axis, ties to the lower one, and the
/// sign there) and its coordinates on it: the other two axes in turn,
/// over the largest.
Direction directionOf(Vec3 d) {
  const float ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  const int m = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  const float inv = 1 / std::fabs(d[m]);
  return {2 * m + (d[m] < 0 ? 1 : 0), d[(m + 1) % 3] * inv, d[(m + 2) % 3] * inv};
}

int cellIndex(float s, int resolution) {
  const float f = (s + 1) * 0.5f * float(resolution);
  if (!(f >= 0)) return 0;
  return f >= float(resolution) ? resolution - 1 : int(f);
}

/// Cells of one face, inclusive.
struct CellRect {
  int face, x0, x1, y0, y1;
  size_t area() const { return size_t(x1 - x0 + 1) * size_t(y1 - y0 + 1); }
};

/// A sphere's cells on one face, kept small (a buffer's sides are at most
/// kMaxResolution cells).
struct SphereCells {
  uint32_t sphere;
  int16_t face, x0, x1, y0, y1;
};

/// The sphere's box, relative to the light.
Aabb boxOf(const LightBuffer::Sphere& s, Vec3 light) {
  const Vec3 centre = Vec3{s.x, s.y, s.z} - light, r{std::fabs(s.radius)};
  return {centre - r, centre + r};
}

/// The cells of `face` in which the box `b` (relative to the light, not
/// holding it) may be seen from the light, grown by `grow` in face
/// coordinates (also across the face's edges); false when there are none.
bool faceCells(const Aabb& b, int face, float grow, int resolution, CellRect& out) {
  const int m = face / 2, a = (m + 1) % 3, c = (m + 2) % 3;
  const bool negative = face & 1;
  // The box's depths along the face's axis, and within the face's pyramid
  // grown by `grow` (where a point's depth times 1 + grow is at least its
  // distance from the axis).
  const float dmax = negative ? -b.lo[m] : b.hi[m];
  const float dmin = negative ? -b.hi[m] : b.lo[m];
  const float within = 1 / (1 + grow);
  const float d0 = std::max({dmin, gap(b.lo[a], b.hi[a]) * within, gap(b.lo[c], b.hi[c]) * within});
  if (!(dmax > 0) || d0 > dmax) return false;
  if (!(d0 > 0)) {  // only a box around the light reaches depth 0; kept whole
    out = {face, 0, resolution - 1, 0, resolution - 1};
    return true;
  }
  // Over depths in [d0, dmax] and the box's span on an axis, the
  // coordinate (span / depth) is largest and smallest at the corners.
  auto span = [&](int axis, int& i0, int& i1) {
    const float q[4] = {b.lo[axis] / d0, b.lo[axis] / dmax, b.hi[axis] / d0, b.hi[axis] / dmax};
    const float lo = std::min({q[0], q[1], q[2], q[3]}) - grow;
    const float hi = std::max({q[0], q[1], q[2], q[3]}) + grow;
    i0 = cellIndex(lo, resolution), i1 = cellIndex(hi, resolution);
    return lo <= 1 && hi >= -1;
  };
  out.face = face;
  return span(a, out.x0, out.x1) && span(c, out.y0, out.y1);
}

/// How far beyond its box a sphere may be seen, in face coordinates: a
/// ray's line passes within 2 kSlack of the light (kSlack, and as much
/// again for the rounding of that check), so seen from the light its
/// points lie within an angle of 4 kSlack / distance of its origin's
/// direction; a face coordinate moves at most twice as fast as the angle.
float growAt(float near) { return 8 * LightBuffer::kSlack / near + kRounding; }

/// Cells along a face's side such that the median box, seen from the
/// light, spans about one cell.
int resolutionFor(std::span<const LightBuffer::Sphere> spheres, Vec3 light,
                  const std::vector<std::pair<float, uint32_t>>& byDistance) {
  std::vector<float> sizes;
  const size_t step = std::max<size_t>(1, spheres.size() / kResolutionSamples);
  for (size_t i = 0; i < spheres.size(); i += step) {
    const Aabb box = boxOf(spheres[i], light);
    if (!(byDistance[i].first >= kNearLimit) || !box.isFinite()) continue;
    const Direction d = directionOf(box.center());
    CellRect r;
    // At a resolution of 2^20 the cells' indices measure the box finely.
    constexpr int kFine = 1 << 20;
    if (!faceCells(box, d.face, 0, kFine, r)) continue;
    sizes.push_back(float(std::max(r.x1 - r.x0, r.y1 - r.y0) + 1) * 2 / float(kFine));
  }
  if (sizes.empty()) return 1;
  std::nth_element(sizes.begin(), sizes.begin() + ptrdiff_t(sizes.size() / 2), sizes.end());
  const float median = sizes[sizes.size() / 2];
  return std::clamp(int(std::ceil(2 / median)), 1, kMaxResolution);
}

}  // namespace

std::unique_ptr<const LightBuffer> LightBuffer::build(std::span<const Sphere> spheres, Vec3 light) {
  auto buffer = std::unique_ptr<LightBuffer>(new LightBuffer);
  buffer->light_ = light;
  const size_t n = spheres.size();
  // Each sphere's distance from the light.
  std::vector<std::pair<float, uint32_t>> byDistance(n);
  for (size_t i = 0; i < n; ++i) {
    const Sphere& s = spheres[i];
    const float d = length(Vec3{s.x, s.y, s.z} - light) - std::fabs(s.radius);
    byDistance[i] = {std::max(0.0f, d), uint32_t(i)};
  }
  const int resolution = buffer->resolution_ = resolutionFor(spheres, light, byDistance);
  // In order of distance from the light, so that every cell's list is.
  std::sort(byDistance.begin(), byDistance.end());

  std::vector<SphereCells> rects;
  rects.reserve(n * 2);
  CellRect window[6];
  for (int f = 0; f < 6; ++f) window[f] = {f, resolution, -1, resolution, -1};
  size_t entries = 0;
  const size_t maxEntries = kMaxEntriesPerSphere * n + 65536;
  for (const auto& [near, i] : byDistance) {
    const Aabb box = boxOf(spheres[i], light);
    if (!(near >= kNearLimit) || !box.isFinite()) {
      buffer->everywhere_.push_back(spheres[i]);
      if (buffer->everywhere_.size() > kMaxEverywhere) return nullptr;
      continue;
    }
    const float grow = growAt(near);
    for (int f = 0; f < 6; ++f) {
      CellRect r;
      if (!faceCells(box, f, grow, resolution, r)) continue;
      entries += r.area();
      if (entries > maxEntries) return nullptr;
      rects.push_back({i, int16_t(f), int16_t(r.x0), int16_t(r.x1), int16_t(r.y0), int16_t(r.y1)});
      CellRect& w = window[f];
      w.x0 = std::min(w.x0, r.x0), w.x1 = std::max(w.x1, r.x1);
      w.y0 = std::min(w.y0, r.y0), w.y1 = std::max(w.y1, r.y1);
    }
  }

  int32_t cells = 0;
  FaceWindows& faces = buffer->faces_;
  for (int f = 0; f < 6; ++f) {
    if (window[f].x1 < window[f].x0) continue;
    faces.x0[f] = window[f].x0, faces.y0[f] = window[f].y0;
    faces.width[f] = window[f].x1 - window[f].x0 + 1;
    faces.height[f] = window[f].y1 - window[f].y0 + 1;
    faces.firstCell[f] = cells;
    cells += faces.width[f] * faces.height[f];
  }
  auto cellOf = [&](int f, int x, int y) {
    return size_t(faces.firstCell[f] + (y - faces.y0[f]) * faces.width[f] + (x - faces.x0[f]));
  };
  std::vector<int32_t>& start = buffer->cellStart_;
  // One cell at least, so that a look-up outside every window has one to read.
  start.assign(size_t(std::max(cells, 1)) + 1, 0);
  for (const SphereCells& r : rects)
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) ++start[cellOf(r.face, x, y) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  buffer->entries_.resize(entries);
  std::vector<int32_t> cursor(start.begin(), start.end() - 1);
  for (const SphereCells& r : rects)
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x)
        buffer->entries_[size_t(cursor[cellOf(r.face, x, y)]++)] = spheres[r.sphere];
  return buffer;
}

std::span<const LightBuffer::Sphere> LightBuffer::cell(Vec3 fromLight) const {
  const Direction d = directionOf(fromLight);
  const int f = d.face;
  const int x = cellIndex(d.s, resolution_) - faces_.x0[f];
  const int y = cellIndex(d.t, resolution_) - faces_.y0[f];
  if (x < 0 || y < 0 || x >= faces_.width[f] || y >= faces_.height[f]) return {};
  const auto k = size_t(faces_.firstCell[f] + y * faces_.width[f] + x);
  return {entries_.data() + cellStart_[k], size_t(cellStart_[k + 1] - cellStart_[k])};
}

}  // namespace paprsek::fast
