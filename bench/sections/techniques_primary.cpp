// Section "techniques", second table: primary rays alone, FastScene's
// primary packet query over every tile of the image, with the per-frame
// techniques of primary rays (3.1.1 precompute, 3.1.2 eye at the origin,
// 3.1.4 screen-space bounds) on and off. A frame's shadow rays and shading
// stay out of it, so the share these techniques act on shows alone. Each
// timed run prepares the frame's terms too, as a moving camera must.

#include <iostream>

#include "render/core/tile.h"
#include "render/fast/fast_scene.h"
#include "render/fast/primary_frame.h"
#include "render/fast/primary_rays.h"
#include "scene_gen.h"
#include "sections/sections.h"
#include "timing.h"

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "techniques_primary";
const char* const kThesisScenes[] = {"spheres", "mirrors", "textured"};

struct PrimaryVariant {
  const char* label;
  bool precompute, eyeAtOrigin, screenBounds;
};

constexpr PrimaryVariant kVariants[] = {{"all on (default)", true, true, true},
                                        {"no precompute", false, true, true},
                                        {"no eye at origin", true, false, true},
                                        {"no screen bounds", true, true, false},
                                        {"none of these three", false, false, false}};

/// Prepares the frame, then traces every pixel's primary ray in 4 x 4
/// packets tile by tile; returns the rays that hit.
uint64_t traceImage(const FastScene& scene, const Camera& camera, const RenderSettings& s,
                    PrimaryFrame& frame) {
  scene.preparePrimary(camera, s, frame);
  TraceCounters c;
  uint64_t hits = 0;
  for (size_t t = 0; t < tileCount(s.width, s.height); ++t) {
    const TileRect tile = tileRect(t, s.width, s.height);
    const int64_t listed = frame.screenBounds ? int64_t(frame.tiles.tileAt(tile.x0, tile.y0)) : -1;
    for (int by = tile.y0; by < tile.y1; by += 4)
      for (int bx = tile.x0; bx < tile.x1; bx += 4) {
        const vfloat<16> px([&](int lane) { return float(bx + lane % 4) + 0.5f; });
        const vfloat<16> py([&](int lane) { return float(by + lane / 4) + 0.5f; });
        RayPacket<16> r = primaryRays<16>(camera, px, py, s.width, s.height);
        const PacketFootprint fp{listed, float(bx), float(by), float(bx + 4), float(by + 4)};
        scene.intersectPrimary(r, vmask<16>(true), frame, fp, c);
        hits += uint64_t(stdx::popcount(r.prim != kNoPrimitive));
      }
  }
  return hits;
}

void measureScene(Context& ctx, const char* name, Size size, Table& table) {
  const BenchOptions& o = ctx.options();
  const auto scene = loadNamedScene(o.scenesDir, name);
  const Camera camera = sceneCamera(*scene);
  const World world(*scene, 0);
  const FastScene precomputed(world, {AccelKind::Bvh, true}), plain(world, {AccelKind::Bvh, false});
  std::vector<PrimaryFrame> frames(std::size(kVariants));
  std::vector<std::function<void()>> runs;
  for (size_t i = 0; i < std::size(kVariants); ++i) {
    const PrimaryVariant& v = kVariants[i];
    RenderSettings s;
    s.width = size.width, s.height = size.height;
    s.precompute = v.precompute, s.eyeAtOrigin = v.eyeAtOrigin, s.screenBounds = v.screenBounds;
    const FastScene& fast = v.precompute ? precomputed : plain;
    runs.push_back([&fast, &camera, s, &frame = frames[i]] { traceImage(fast, camera, s, frame); });
  }
  const auto ms = timeInterleaved(o.reps, runs);
  const double base = median(ms[0]), rays = double(size.width) * size.height;
  for (size_t i = 0; i < std::size(kVariants); ++i) {
    const double m = median(ms[i]);
    table.addRow({name, std::to_string(size.width) + "x" + std::to_string(size.height),
                  kVariants[i].label, fixed(m, 2), fixed(rays / m / 1000, 2), ratio(m, base)});
    ctx.report().add(kSection, {{"case", name},
                                {"width", size.width},
                                {"height", size.height},
                                {"variant", kVariants[i].label},
                                {"median_ms", m},
                                {"mrays", rays / m / 1000}});
  }
}

}  // namespace

void runPrimaryRaysTable(Context& ctx) {
  const Size size = ctx.options().full ? Size{1280, 720} : Size{640, 480};
  Table table("techniques: primary rays alone, 1 thread, x16 (median of prepare + trace)",
              {"case", "size", "variant", "ms", "Mrays/s", "time vs all on"});
  for (const char* name : kThesisScenes) {
    std::cout << kSection << ": " << name << "..." << std::endl;
    measureScene(ctx, name, size, table);
  }
  table.print(std::cout);
}

}  // namespace paprsek::bench
