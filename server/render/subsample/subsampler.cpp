#include "render/subsample/subsampler.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <type_traits>

#include "grid/cell_geometry.h"
#include "grid/quantize.h"
#include "grid/reconstruct.h"
#include "render/fast/fast_queries.h"
#include "render/subsample/cell_fill.h"
#include "render/subsample/corner_objects.h"
#include "render/subsample/packet_points.h"
#include "render/subsample/sample_policies.h"

namespace paprsek {
namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

constexpr size_t kSamplesPerTask = 64;  // four packets
constexpr size_t kEdgePixelsPerTask = 64;
constexpr size_t kCellsPerTask = 16;
constexpr size_t kClassifyPerTask = 512;
// Texture coordinates may jump inside a cell (a sphere's seam, a wrapped
// tile); a cell whose corners' coordinates spread wider than this splits,
// unless they lie on one plane (Shape::planarMapping).
constexpr float kMaxUvSpread = 0.5f;

size_t taskCount(size_t items, size_t perTask) { return (items + perTask - 1) / perTask; }

float spread(float a, float b, float c, float d) {
  return std::max({a, b, c, d}) - std::min({a, b, c, d});
}

using Corners = std::array<const grid::Sample*, 4>;

template <class Get>
bool spreadsBeyond(const Corners& s, float limit, Get&& get) {
  auto channel = [&](auto pick) {
    return spread(pick(get(*s[0])), pick(get(*s[1])), pick(get(*s[2])), pick(get(*s[3])));
  };
  return channel([](const grid::Rgb& c) { return c.r; }) > limit ||
         channel([](const grid::Rgb& c) { return c.g; }) > limit ||
         channel([](const grid::Rgb& c) { return c.b; }) > limit;
}

bool sameTexture(const Corners& q) {
  for (const grid::Sample* s : q)
    if (s->texture != q[0]->texture) return false;
  return true;
}

bool coordinatesClose(const Corners& q) {
  return !(spread(q[0]->u, q[1]->u, q[2]->u, q[3]->u) > kMaxUvSpread ||
           spread(q[0]->v, q[1]->v, q[2]->v, q[3]->v) > kMaxUvSpread);
}

/// Whether the colours the rule blends (a textured cell's modulating and
/// additive ones) differ by at most `limit` in every channel.
bool coloursAgree(const Corners& q, float limit) {
  if (q[0]->texture < 0)
    return !spreadsBeyond(q, limit, [](const grid::Sample& x) { return x.color; });
  return !spreadsBeyond(q, limit, [](const grid::Sample& x) { return x.modulate; }) &&
         !spreadsBeyond(q, limit, [](const grid::Sample& x) { return x.add; });
}

}  // namespace

/// One frame's tracing state: the queries, the camera and the scene's
/// texture numbering and key layout.
template <class Queries>
struct Subsampler::Frame {
  Subsampler& self;
  const Queries& queries;
  const World& world;
  const FrameRequest& request;
  ThreadPool& pool;
  TextureTable textures;
  KeyLayout layout;

  Frame(Subsampler& s, const Queries& q, const World& w, const FrameRequest& r, ThreadPool& p)
      : self(s),
        queries(q),
        world(w),
        request(r),
        pool(p),
        textures(w.scene()),
        layout(w.objectCount(), w.lights().size()) {}

  const RenderSettings& settings() const { return request.settings; }

  void traceSample(uint32_t index, TraceCounters& counters) {
    grid::GridFrame& g = *self.grid_;
    auto [lx, ly] = self.positions_[index];
    const float x = grid::latticeToImage(lx, g.latticeWidth(), g.width);
    const float y = grid::latticeToImage(ly, g.latticeHeight(), g.height);
    const Ray ray = request.camera.ray(x, y, g.width, g.height);
    grid::Sample& sample = self.samples_[index] = {};
    self.paths_[index] = {};
    detail::RecordingPolicy<Queries> policy{{queries},
                                            world,
                                            textures,
                                            settings(),
                                            self.paths_[index],
                                            sample,
                                            request.camera.forward()};
    Color c = detail::traceRayWith(policy, world, ray, 0, RayKind::Primary, settings(), counters);
    sample.color = detail::toRgb(c);
    finishSample(index);
  }

  /// Quantised as the grid travels (grid_codec.h), so that every
  /// reconstruction of this grid, here or at a receiver, is the same.
  void finishSample(uint32_t index) {
    grid::Sample& s = self.samples_[index];
    s.color = grid::quantize(s.color);
    s.modulate = grid::quantize(s.modulate);
    s.add = grid::quantize(s.add);
    s.u = grid::quantizeCoordinate(s.u), s.v = grid::quantizeCoordinate(s.v);
    if (s.texture >= 0) s.depth = grid::quantizeDepth(s.depth);
    self.keys_[index] = layout.key(self.paths_[index]);
  }

  static constexpr bool kPackets = std::is_same_v<Queries, FastQueries>;

  /// Up to kPointLanes pending samples from `first`, as one packet.
  void traceSamplePacket(const uint32_t* first, int count, PointTracer& tracer) {
    grid::GridFrame& g = *self.grid_;
    float xs[kPointLanes], ys[kPointLanes];
    Color colors[kPointLanes];
    PacketRecord<kPointLanes> record;
    record.textures = &textures;
    record.forward = request.camera.forward();
    for (int i = 0; i < count; ++i) {
      auto [lx, ly] = self.positions_[first[i]];
      xs[i] = grid::latticeToImage(lx, g.latticeWidth(), g.width);
      ys[i] = grid::latticeToImage(ly, g.latticeHeight(), g.height);
      record.paths[i] = &(self.paths_[first[i]] = {});
      record.samples[i] = &(self.samples_[first[i]] = {});
    }
    tracer.trace(xs, ys, count, colors, &record);
    for (int i = 0; i < count; ++i) {
      self.samples_[first[i]].color = detail::toRgb(colors[i]);
      finishSample(first[i]);
    }
  }

  void tracePending() {
    const std::vector<uint32_t>& pending = self.pending_;
    const size_t tasks = taskCount(pending.size(), kSamplesPerTask);
    self.chunkCounters_.assign(tasks, TraceCounters{});
    pool.parallelFor(tasks, [&](size_t t) {
      const size_t end = std::min(pending.size(), (t + 1) * kSamplesPerTask);
      if constexpr (kPackets) {
        PointTracer tracer(queries.scene, world, request, self.chunkCounters_[t], queries.primary);
        for (size_t i = t * kSamplesPerTask; i < end; i += kPointLanes)
          traceSamplePacket(&pending[i], int(std::min<size_t>(kPointLanes, end - i)), tracer);
      } else {
        for (size_t i = t * kSamplesPerTask; i < end; ++i)
          traceSample(pending[i], self.chunkCounters_[t]);
      }
    });
    for (const TraceCounters& c : self.chunkCounters_) total += c;
    self.pending_.clear();
  }

  /// Edge cells traced in full go through the packet shader together,
  /// pixel lists of neighbouring cells side by side.
  bool packetEdges() const {
    const RenderSettings& s = settings();
    return kPackets && s.samplesPerAxis == 1 && !s.subsample.edgeCornerObjectsOnly;
  }

  void traceEdgePixels(Image8& image) {
    if constexpr (kPackets) {
      std::vector<uint32_t>& pixels = self.edgePixels_;
      pixels.clear();
      const std::vector<grid::Cell>& cells = self.grid_->cells;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].fill != grid::CellFill::Traced || self.leafEdge_[i] != 1) continue;
        const grid::CellBox& box = self.boxes_[i];
        for (int y = box.rows.begin; y < box.rows.end; ++y)
          for (int x = box.columns.begin; x < box.columns.end; ++x)
            pixels.push_back(uint32_t(y) * uint32_t(image.width) + uint32_t(x));
      }
      const size_t tasks = taskCount(pixels.size(), kEdgePixelsPerTask);
      std::vector<TraceCounters>& taskCounters = self.chunkCounters_;
      taskCounters.assign(tasks, TraceCounters{});
      pool.parallelFor(tasks, [&](size_t t) {
        const size_t end = std::min(pixels.size(), (t + 1) * kEdgePixelsPerTask);
        PointTracer tracer(queries.scene, world, request, taskCounters[t], queries.primary);
        for (size_t i = t * kEdgePixelsPerTask; i < end; i += kPointLanes) {
          const int n = int(std::min<size_t>(kPointLanes, end - i));
          float xs[kPointLanes], ys[kPointLanes];
          uint8_t* out[kPointLanes];
          for (int k = 0; k < n; ++k) {
            const uint32_t pixel = pixels[i + size_t(k)];
            xs[k] = float(pixel % uint32_t(image.width)) + 0.5f;
            ys[k] = float(pixel / uint32_t(image.width)) + 0.5f;
            out[k] = &image.pixels[size_t(pixel) * 3];
          }
          tracer.trace(xs, ys, n, out);
        }
      });
      for (const TraceCounters& c : taskCounters) total += c;
    }
  }

  std::vector<uint32_t> cornerObjects(const grid::Cell& cell) const {
    std::vector<uint32_t> objects;
    for (uint32_t corner : cell.corners) {
      const SamplePath& p = self.paths_[corner];
      for (int i = 0; i < p.count; ++i)
        if (uint32_t code = p.nodes[size_t(i)].object; code != kMissCode)
          objects.push_back(code - 1);
    }
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
    return objects;
  }

  /// Whether the cell's corners saw the same objects node by node; if so,
  /// `known` gets per node the lights they all agree on.
  bool sameObjects(const grid::Cell& cell, std::array<uint32_t, kMaxPathNodes>& known) const {
    const SamplePath& a = self.paths_[cell.corners[0]];
    if (a.overflow) return false;
    known.fill(~0u);
    for (size_t k = 1; k < 4; ++k) {
      const SamplePath& b = self.paths_[cell.corners[k]];
      if (b.overflow || b.count != a.count) return false;
      for (size_t i = 0; i < a.count; ++i) {
        if (b.nodes[i].object != a.nodes[i].object) return false;
        known[i] &= ~(a.nodes[i].lights ^ b.nodes[i].lights);
      }
    }
    return true;
  }

  /// A uniform cell's pixel against its corners' path; a pixel whose rays
  /// leave that path (an object fell between the samples) is traced fully.
  Color tracePixelPinned(int x, int y, const SamplePath& path, TraceCounters& c, size_t& strays) {
    const RenderSettings& s = settings();
    bool strayed = false;
    Color color = detail::averageOverPixel(request.camera, s, x, y, [&](const Ray& ray) {
      detail::PinnedPolicy pinned{world, path};
      Color k = detail::traceRayWith(pinned, world, ray, 0, RayKind::Primary, s, c);
      strayed |= !pinned.followedPath();
      return k;
    });
    if (!strayed) return color;
    ++strays;
    return detail::renderPixelWith(queries, world, request.camera, s, x, y, c);
  }

  /// `tracer`: the task's packet tracer (fast tracer only).
  template <class Tracer>
  void fillTraced(size_t cellIndex, Image8& image, TraceCounters& c, size_t& strays,
                  Tracer* tracer) {
    const grid::Cell& cell = self.grid_->cells[cellIndex];
    const grid::CellBox& box = self.boxes_[cellIndex];
    if constexpr (kPackets) {
      if (!self.leafEdge_[cellIndex] && settings().samplesPerAxis == 1) {
        strays += tracer->tracePinned(self.paths_[cell.corners[grid::kTopLeft]], box.columns.begin,
                                      box.rows.begin, box.columns.end, box.rows.end, image);
        return;
      }
    }
    auto each = [&](auto&& pixel) {
      for (int y = box.rows.begin; y < box.rows.end; ++y)
        for (int x = box.columns.begin; x < box.columns.end; ++x)
          storeColor(image.at(x, y), pixel(x, y));
    };
    const RenderSettings& s = settings();
    if constexpr (kPackets) {
      // An edge whose corners saw the same objects (a shadow edge) is
      // pinned too, with shadow rays for the lights they disagree on only.
      std::array<uint32_t, kMaxPathNodes> known;
      if (self.leafEdge_[cellIndex] && settings().samplesPerAxis == 1 && sameObjects(cell, known)) {
        self.leafEdge_[cellIndex] = 2;
        strays +=
            tracer->tracePinned(self.paths_[cell.corners[grid::kTopLeft]], box.columns.begin,
                                box.rows.begin, box.columns.end, box.rows.end, image, known.data());
        return;
      }
    }
    if (self.leafEdge_[cellIndex] && packetEdges()) return;  // traced by traceEdgePixels
    if (!self.leafEdge_[cellIndex]) {
      const SamplePath& path = self.paths_[cell.corners[grid::kTopLeft]];
      each([&](int x, int y) { return tracePixelPinned(x, y, path, c, strays); });
    } else if (s.subsample.edgeCornerObjectsOnly) {
      const CornerObjects<Queries> q{queries, world, cornerObjects(cell)};
      each([&](int x, int y) {
        return detail::renderPixelWith(q, world, request.camera, s, x, y, c);
      });
    } else {
      each([&](int x, int y) {
        return detail::renderPixelWith(queries, world, request.camera, s, x, y, c);
      });
    }
  }

  void fill(Image8& image) {
    const std::vector<grid::Cell>& cells = self.grid_->cells;
    const size_t tasks = taskCount(cells.size(), kCellsPerTask);
    self.chunkCounters_.assign(tasks, TraceCounters{});
    self.chunkStrays_.assign(tasks, 0);
    self.boxes_.resize(cells.size());
    pool.parallelFor(tasks, [&](size_t t) {
      const size_t end = std::min(cells.size(), (t + 1) * kCellsPerTask);
      std::optional<PointTracer> tracer;
      if constexpr (kPackets)
        tracer.emplace(queries.scene, world, request, self.chunkCounters_[t], queries.primary);
      for (size_t i = t * kCellsPerTask; i < end; ++i) {
        self.boxes_[i] = grid::cellBox(*self.grid_, cells[i]);
        if (cells[i].fill == grid::CellFill::Traced)
          fillTraced(i, image, self.chunkCounters_[t], self.chunkStrays_[t],
                     tracer ? &*tracer : nullptr);
        else if (settings().subsample.gridOnly)
          continue;
        else if (cells[i].fill == grid::CellFill::Interpolate)
          interpolateCell(*self.grid_, cells[i], self.boxes_[i], image.pixels.data());
        else if (cells[i].fill == grid::CellFill::Textured)
          texturedCell(*self.grid_, cells[i], self.boxes_[i], textures, image.pixels.data());
        else
          grid::reconstructCell(*self.grid_, cells[i], &textures, image.pixels.data());
      }
    });
    for (const TraceCounters& c : self.chunkCounters_) total += c;
    for (size_t s : self.chunkStrays_) totalStrays += s;
    if (packetEdges()) traceEdgePixels(image);
  }

  TraceCounters total;
  size_t totalStrays = 0;
};

void Subsampler::start(const FrameRequest& request, grid::GridFrame& g) {
  settings_ = &request.settings;
  grid_ = &g;
  const RenderSettings& s = request.settings;
  g.width = s.width, g.height = s.height, g.scale = 1;
  g.baseWidth = s.subsample.gridWidth, g.baseHeight = s.subsample.gridHeight;
  g.depth = s.subsample.depth;
  g.samples.clear(), g.cells.clear(), g.tracedPixels.clear();
  // Sized like the last frame (or a few samples per base corner at first),
  // so that a steady stream of frames allocates nothing.
  const size_t baseSamples = size_t(g.baseWidth + 1) * size_t(g.baseHeight + 1);
  const size_t expected = 4 * baseSamples;
  nodes_.clear(), active_.clear(), nextActive_.clear(), pending_.clear(), leafEdge_.clear();
  nodes_.reserve(2 * expected), pending_.reserve(expected), leafEdge_.reserve(expected);
  active_.reserve(expected), nextActive_.reserve(expected), outcomes_.reserve(expected);
  sampleCount_ = 0;

  const uint32_t span = g.cellSpan(0), bw = uint32_t(g.baseWidth), bh = uint32_t(g.baseHeight);
  for (uint32_t j = 0; j <= bh; ++j)
    for (uint32_t i = 0; i <= bw; ++i) addSample(i * span, j * span);
  for (uint32_t j = 0; j < bh; ++j)
    for (uint32_t i = 0; i < bw; ++i) {
      const uint32_t tl = j * (bw + 1) + i, bl = tl + bw + 1;
      active_.push_back(uint32_t(nodes_.size()));
      nodes_.push_back({i * span,
                        j * span,
                        0,
                        false,
                        grid::CellFill::Interpolate,
                        {tl, tl + 1, bl, bl + 1},
                        -1});
    }
}

uint32_t Subsampler::addSample(uint32_t x, uint32_t y) {
  // The per-sample arrays only grow (and are filled by the tracing tasks),
  // so making a sample writes nothing but its position.
  const uint32_t index = uint32_t(sampleCount_++);
  if (index == positions_.size()) {
    const size_t size = 2 * positions_.size() + 4096;
    positions_.resize(size), samples_.resize(size), paths_.resize(size), keys_.resize(size);
  }
  positions_[index] = {x, y};
  pending_.push_back(index);
  return index;
}

uint32_t Subsampler::sampleAt(uint32_t x, uint32_t y) {
  return shared_.findOrAdd(x, y, [&] { return addSample(x, y); });
}

std::array<const grid::Sample*, 4> Subsampler::cornerSamples(const Node& n) const {
  const auto& c = n.corners;
  return {&samples_[c[0]], &samples_[c[1]], &samples_[c[2]], &samples_[c[3]]};
}

bool Subsampler::uniform(const Node& n) const {
  const auto& c = n.corners;
  for (int k = 1; k < 4; ++k)
    if (!agree(keys_[c[0]], paths_[c[0]], keys_[c[size_t(k)]], paths_[c[size_t(k)]])) return false;
  const Corners q = cornerSamples(n);
  if (!oneRule(n, q)) return false;
  const float contrast = settings_->subsample.contrast;
  return contrast <= 0 || coloursAgree(q, contrast);
}

bool Subsampler::blends(const Node& n) const {
  const SubsampleSettings& s = settings_->subsample;
  if (s.fill != UniformFill::Interpolate || s.edgeContrast <= 0) return false;
  const Corners q = cornerSamples(n);
  return oneRule(n, q) && coloursAgree(q, s.edgeContrast);
}

bool Subsampler::oneRule(const Node& n, const Corners& q) const {
  if (!sameTexture(q)) return false;
  return q[0]->texture < 0 || coordinatesClose(q) || onOnePlane(n);
}

bool Subsampler::onOnePlane(const Node& n) const {
  const uint32_t object = paths_[n.corners[0]].nodes[0].object;
  for (uint32_t c : n.corners)
    if (paths_[c].count == 0 || paths_[c].nodes[0].object != object) return false;
  return object != kMissCode && world_->placedShape(object - 1)->planarMapping();
}

bool Subsampler::canSplit(const Node& n) const {
  if (n.level >= grid_->depth) return false;
  const grid::CellBox b = grid::cellBox(*grid_, n.x, n.y, n.level);
  const SubsampleSettings& s = settings_->subsample;
  if (s.edge == EdgeFill::Trace) {
    // A mixed cell whose pixels are traced anyway traces them rather than
    // split: with interpolation, one of at most 2 x 2 pixels (its quarters
    // would be single pixels sampled at their corners, five more samples
    // to learn what four traced pixels give exactly); with exact fill, one
    // that fits a packet (its uniform quarters would be traced too).
    if (s.fill == UniformFill::Exact ? b.pixelCount() <= kPointLanes
                                     : b.columns.size() <= 2 && b.rows.size() <= 2)
      return false;
  }
  return b.x1 - b.x0 > 1 || b.y1 - b.y0 > 1;  // cells stop at about one pixel
}

void Subsampler::split(uint32_t index) {
  const Node n = nodes_[index];
  const uint32_t h = grid_->cellSpan(n.level + 1);
  const auto [tl, tr, bl, br] = n.corners;
  const uint32_t top = sampleAt(n.x + h, n.y), left = sampleAt(n.x, n.y + h);
  const uint32_t mid = addSample(n.x + h, n.y + h), right = sampleAt(n.x + 2 * h, n.y + h);
  const uint32_t bottom = sampleAt(n.x + h, n.y + 2 * h);
  const uint8_t level = uint8_t(n.level + 1);
  nodes_[index].firstChild = int32_t(nodes_.size());
  const std::array<Node, 4> children{{
      {n.x, n.y, level, false, grid::CellFill::Interpolate, {tl, top, left, mid}, -1},
      {n.x + h, n.y, level, false, grid::CellFill::Interpolate, {top, tr, mid, right}, -1},
      {n.x, n.y + h, level, false, grid::CellFill::Interpolate, {left, mid, bl, bottom}, -1},
      {n.x + h, n.y + h, level, false, grid::CellFill::Interpolate, {mid, right, bottom, br}, -1},
  }};
  for (const Node& c : children) {
    nextActive_.push_back(uint32_t(nodes_.size()));
    nodes_.push_back(c);
  }
}

Subsampler::Outcome Subsampler::classify(const Node& n) const {
  if (uniform(n)) return Outcome::Uniform;
  if (canSplit(n)) return Outcome::Split;
  return blends(n) ? Outcome::Blend : Outcome::Edge;
}

void Subsampler::apply(uint32_t index, Outcome outcome) {
  Node& n = nodes_[index];
  const SubsampleSettings& s = settings_->subsample;
  const bool textured = samples_[n.corners[0]].texture >= 0;
  const grid::CellFill interpolated =
      textured ? grid::CellFill::Textured : grid::CellFill::Interpolate;
  switch (outcome) {
    case Outcome::Uniform:
      n.fill = s.fill == UniformFill::Exact ? grid::CellFill::Traced : interpolated;
      return;
    case Outcome::Split:
      return split(index);
    case Outcome::Blend:
      n.edge = true;
      n.fill = interpolated;
      return;
    case Outcome::Edge:
      n.edge = true;
      n.fill = s.edge == EdgeFill::Trace ? grid::CellFill::Traced : grid::CellFill::Corner;
      return;
  }
}

void Subsampler::emitLeaves(uint32_t index) {
  const Node& n = nodes_[index];
  if (n.firstChild >= 0) {
    for (uint32_t k = 0; k < 4; ++k) emitLeaves(uint32_t(n.firstChild) + k);
    return;
  }
  grid_->cells.push_back({n.x, n.y, n.level, n.fill, n.corners});
  leafEdge_.push_back(n.edge);
}

template <class Queries>
void Subsampler::render(const Queries& queries, const World& world, const FrameRequest& request,
                        Image8& image, grid::GridFrame& grid, ThreadPool& pool,
                        const CancelToken* cancel, SubsampleStats& stats, TraceCounters& counters) {
  auto sampleStart = Clock::now();
  world_ = &world;
  start(request, grid);
  Frame<Queries> frame(*this, queries, world, request, pool);
  frame.tracePending();
  while (!active_.empty() && !(cancel && cancel->cancelled())) {
    // This pass splits cells of one level: their new points are that
    // level's, spaced half a cell apart.
    const int level = nodes_[active_.front()].level;
    auto splitStart = Clock::now();
    // Decide every cell of the level on the pool, then make the splits in
    // order (the grid's canonical sample order) with their shared points.
    outcomes_.resize(active_.size());
    pool.parallelFor(taskCount(active_.size(), kClassifyPerTask), [&](size_t t) {
      const size_t end = std::min(active_.size(), (t + 1) * kClassifyPerTask);
      for (size_t i = t * kClassifyPerTask; i < end; ++i)
        outcomes_[i] = classify(nodes_[active_[i]]);
    });
    const size_t splits = size_t(std::count(outcomes_.begin(), outcomes_.end(), Outcome::Split));
    shared_.reset(4 * splits, std::max(0, grid.depth - level - 1));  // up to 4 shared points each
    for (size_t i = 0; i < active_.size(); ++i) apply(active_[i], outcomes_[i]);
    stats.splitMs += millisecondsSince(splitStart);
    stats.deepestLevel = nodes_[active_.back()].level;
    frame.tracePending();
    active_.swap(nextActive_);
    nextActive_.clear();
  }
  const uint32_t baseCells = uint32_t(grid.baseWidth) * uint32_t(grid.baseHeight);
  auto leavesStart = Clock::now();
  for (uint32_t n = 0; n < baseCells; ++n) emitLeaves(n);
  stats.splitMs += millisecondsSince(leavesStart);
  grid.samples.assign(samples_.begin(), samples_.begin() + ptrdiff_t(sampleCount_));
  stats.samples = grid.samples.size();
  stats.sampleMs = millisecondsSince(sampleStart);

  auto fillStart = Clock::now();
  if (!(cancel && cancel->cancelled())) {
    frame.fill(image);
  } else {  // the frame is abandoned: its grid stays whole, its pixels partial
    boxes_.resize(grid.cells.size());
    for (size_t i = 0; i < grid.cells.size(); ++i) boxes_[i] = grid::cellBox(grid, grid.cells[i]);
  }
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    const grid::Cell& cell = grid.cells[i];
    const size_t pixels = size_t(boxes_[i].pixelCount());
    ++stats.cellsByFill[size_t(cell.fill)];
    if (cell.fill != grid::CellFill::Traced) {
      stats.pixelsInterpolated += pixels;
      const bool interpolated = cell.fill != grid::CellFill::Corner;
      if (leafEdge_[i] && interpolated) ++stats.blendedCells;
      continue;
    }
    stats.pixelsTraced += pixels;
    ++(leafEdge_[i] ? stats.edgeCells : stats.exactCells);
  }
  stats.edgeCells += stats.cellsByFill[size_t(grid::CellFill::Corner)] + stats.blendedCells;
  copyTracedPixels(image, grid);
  stats.strayedPixels = frame.totalStrays;
  stats.fillMs = millisecondsSince(fillStart);
  counters += frame.total;
}

void Subsampler::copyTracedPixels(const Image8& image, grid::GridFrame& grid) const {
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    if (grid.cells[i].fill != grid::CellFill::Traced) continue;
    const grid::CellBox& box = boxes_[i];
    for (int y = box.rows.begin; y < box.rows.end; ++y) {
      const uint8_t* row = image.at(box.columns.begin, y);
      grid.tracedPixels.insert(grid.tracedPixels.end(), row, row + size_t(box.columns.size()) * 3);
    }
  }
}

template void Subsampler::render<World>(const World&, const World&, const FrameRequest&, Image8&,
                                        grid::GridFrame&, ThreadPool&, const CancelToken*,
                                        SubsampleStats&, TraceCounters&);
template void Subsampler::render<FastQueries>(const FastQueries&, const World&, const FrameRequest&,
                                              Image8&, grid::GridFrame&, ThreadPool&,
                                              const CancelToken*, SubsampleStats&, TraceCounters&);

}  // namespace paprsek
