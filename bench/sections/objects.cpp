// Section "objects": frame time against object count, 1k to 1M spheres on a
// jittered lattice filling a fixed box (radius shrinking as N^(-1/3)), with
// a fixed camera. Build time is reported apart from the frame time.

#include <iostream>

#include "frame_runner.h"
#include "paprsek_tracers.h"
#include "ray_bench.h"
#include "render/fast/fast_scene.h"
#include "scene_gen.h"
#include "sections/sections.h"
#include "timing.h"

namespace paprsek::bench {
namespace {

// Scenes with a floor: every primary ray hits something, so compare distances.
constexpr float kDistanceTolerance = 1e-3f;
constexpr const char* kSection = "objects";
constexpr Size kSize{640, 480};
constexpr size_t kReferenceMaxObjects = 1000;  // the reference tracer is linear in objects
constexpr float kShadowEpsilon = 1e-4f;

// ---------------------------------------------------------------------------
// SETTINGS PLUG-IN (objects): renderer variants at every object count, e.g.
//   {"KD-tree", [](RenderSettings& s) { s.accel = AccelKind::KdTree; }},
// (left out by default: the KD-tree build at 1M objects dominates the run).
// Screen-space bounds against the BVH alone: where the tile lists stop
// paying, FastScene keeps the BVH (its kListedLimit).
// ---------------------------------------------------------------------------
std::vector<Variant> objectVariants() {
  return {{"default", nullptr},
          {"no screen bounds", [](RenderSettings& s) { s.screenBounds = false; }},
          {"no light buffers", [](RenderSettings& s) { s.lightBuffers = false; }}};
}

struct CountResult {
  double buildMs = 0;
  double traceMs = 0;  // FastScene x16: the image's primary and shadow rays
};

std::unique_ptr<FastScene> buildTimed(Context& ctx, const World& world, std::vector<double>& ms) {
  std::unique_ptr<FastScene> fast;
  for (int i = 0; i < std::min(ctx.options().reps, 3); ++i) {
    fast = std::make_unique<FastScene>(world, FastOptions{});
    ms.push_back(fast->buildMs());
  }
  return fast;
}

/// FastScene on its own: build, then primary and shadow rays single and at
/// 16 lanes, checked against the reference tracer where it is quick enough
/// (it is linear in the objects), else against our single-ray path.
CountResult traceDirect(Context& ctx, size_t count, const Scene& scene, double firstTraceMs,
                        Table& table) {
  World world(scene, 0);
  std::vector<double> builds;
  auto fast = buildTimed(ctx, world, builds);
  TracerModes modes;
  modes.push_back(makeFastSingle(*fast));
  modes.push_back(makeFastPacket(*fast, 16));
  auto baseline = count <= kReferenceMaxObjects ? makeReference(world) : makeFastSingle(*fast);
  int threads = ctx.maxThreads();
  SceneRuns runs =
      primaryAndShadow(ctx, modes, *baseline, latticeCamera(), kSize, world.lights()[0].position,
                       kShadowEpsilon, kDistanceTolerance, threads);
  std::string what = std::to_string(count) + " spheres";
  checkAgreement(ctx, kSection, what + " primary rays", runs.primary, baseline->name());
  checkAgreement(ctx, kSection, what + " shadow rays", runs.shadow, baseline->name());
  const ModeRun &prim = runs.primary[1], &shad = runs.shadow[1];  // x16
  CountResult r{median(builds), prim.medianMs + shad.medianMs};
  double perMprim = r.buildMs / (double(fast->primitiveCount()) / 1e6);
  table.addRow({std::to_string(count), fixed(r.buildMs, 1), fixed(perMprim, 1),
                fixed(prim.mrays, 2), fixed(shad.mrays, 2), fixed(r.traceMs, 1),
                ratio(r.traceMs, firstTraceMs > 0 ? firstTraceMs : r.traceMs)});
  ctx.report().add(kSection, {{"type", "direct"},
                              {"count", count},
                              {"build_ms", r.buildMs},
                              {"primitives", fast->primitiveCount()},
                              {"primary", runRecord(prim, Query::Nearest, threads)},
                              {"shadow", runRecord(shad, Query::Any, threads)}});
  return r;
}

}  // namespace

void runObjectsSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  Table direct("objects: FastScene, " + std::to_string(ctx.maxThreads()) + " threads, 640x480, x16",
               {"spheres", "build ms", "build ms/Mprim", "primary Mr/s", "shadow Mr/s",
                "trace ms (prim+shadow)", "vs fewest"});
  Table frames("objects: Renderer::render (first frame includes the build)", caseColumns());
  // The renderer's frames of every count are measured in turn once the
  // rays are done, so that the machine's changes of speed fall on all
  // counts alike: their ratio is the figure.
  std::vector<FrameCase> cases;
  bool renderer = true;
  double firstTraceMs = 0;
  for (size_t count : o.objectCounts) {
    std::cout << kSection << ": " << count << " spheres..." << std::endl;
    auto scene = sphereLattice(count);
    CountResult r = traceDirect(ctx, count, *scene, firstTraceMs, direct);
    if (firstTraceMs == 0) firstTraceMs = r.traceMs;
    if (!renderer) continue;
    cases.push_back({std::to_string(count) + " spheres",
                     scene,
                     latticeCamera(),
                     kSize,
                     ctx.maxThreads(),
                     {{"type", "frame"}, {"count", count}}});
    // Rays slower than the whole case budget: larger counts would only be slower.
    if (r.traceMs > o.caseBudgetSeconds * 1000) {
      renderer = false;
      ctx.report().note(kSection, "renderer frames stopped after " + std::to_string(count) +
                                      " spheres: its rays took longer than the case budget");
    }
  }
  runCasesInTurn(ctx, kSection, frames, cases, objectVariants());
  direct.print(std::cout);
  frames.print(std::cout);
}

}  // namespace paprsek::bench
