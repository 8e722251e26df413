// Section "accel": the SAH BVH against the SAH KD-tree (thesis 3.1.3) on
// every scene: build time, then the same primary and shadow rays through
// FastScene built with each, and frames through the renderer.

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
constexpr const char* kSection = "accel";
constexpr float kShadowEpsilon = 1e-3f;  // scene units: the shipped scenes are metres-sized

// ---------------------------------------------------------------------------
// SETTINGS PLUG-IN (accel): the renderer with each structure
// (RenderSettings::accel); a new structure or option is one more line.
// Light buffers off, so that shadow rays walk the structure too.
// ---------------------------------------------------------------------------
std::vector<Variant> accelVariants() {
  return {{"BVH", [](RenderSettings& s) { s.accel = AccelKind::Bvh, s.lightBuffers = false; }},
          {"KD-tree",
           [](RenderSettings& s) { s.accel = AccelKind::KdTree, s.lightBuffers = false; }}};
}

struct Built {
  const char* name;
  std::unique_ptr<FastScene> scene;
  std::vector<double> buildMs;
};

Built build(Context& ctx, const World& world, AccelKind kind, const char* name) {
  Built b{name, nullptr, {}};
  for (int i = 0; i < std::min(ctx.options().reps, 3); ++i) {
    b.scene = std::make_unique<FastScene>(world, FastOptions{kind});
    b.buildMs.push_back(b.scene->buildMs());
  }
  return b;
}

void addRuns(Context& ctx, Table& rays, const std::string& scene, Query q,
             const std::vector<ModeRun>& runs, int threads) {
  const char* kind = q == Query::Nearest ? "primary" : "shadow";
  for (const ModeRun& r : runs) {
    rays.addRow(
        {scene, kind, r.mode, fixed(r.mrays, 2), fixed(r.medianMs, 1), percent(r.agreement)});
    Json record = {{"type", "rays"}, {"case", scene}};
    record.update(runRecord(r, q, threads));
    ctx.report().add(kSection, record);
  }
}

void addBuilds(Context& ctx, Table& builds, const std::string& name,
               std::initializer_list<const Built*> built) {
  for (const Built* b : built) {
    builds.addRow(
        {name, b->name, std::to_string(b->scene->primitiveCount()), fixed(median(b->buildMs), 2)});
    ctx.report().add(kSection, {{"type", "build"},
                                {"case", name},
                                {"accel", b->name},
                                {"primitives", b->scene->primitiveCount()},
                                {"build_ms", median(b->buildMs)}});
  }
}

/// Build and trace with both structures on one scene, every mode checked
/// against the reference tracer.
void compareStructures(Context& ctx, const std::string& name, const Scene& scene, Table& builds,
                       Table& rays) {
  World world(scene, 0);
  Built bvh = build(ctx, world, AccelKind::Bvh, "BVH");
  Built kd = build(ctx, world, AccelKind::KdTree, "KD-tree");
  addBuilds(ctx, builds, name, {&bvh, &kd});
  TracerModes modes;
  modes.push_back(makeFastSingle(*bvh.scene, "BVH x1"));
  modes.push_back(makeFastPacket(*bvh.scene, 16, "BVH x16"));
  modes.push_back(makeFastSingle(*kd.scene, "KD x1"));
  modes.push_back(makeFastPacket(*kd.scene, 16, "KD x16"));
  if (world.lights().empty()) return;
  Size size = ctx.options().full ? Size{1280, 720} : Size{640, 480};
  int threads = ctx.maxThreads();
  auto reference = makeReference(world);
  SceneRuns runs =
      primaryAndShadow(ctx, modes, *reference, sceneCamera(scene), size, world.lights()[0].position,
                       kShadowEpsilon, kDistanceTolerance, threads);
  checkAgreement(ctx, kSection, name + " primary rays", runs.primary, "reference");
  checkAgreement(ctx, kSection, name + " shadow rays", runs.shadow, "reference");
  addRuns(ctx, rays, name, Query::Nearest, runs.primary, threads);
  addRuns(ctx, rays, name, Query::Any, runs.shadow, threads);
}

}  // namespace

void runAccelSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  Table builds("accel: build time (median)", {"scene", "structure", "primitives", "build ms"});
  Table rays("accel: FastScene queries, " + std::to_string(ctx.maxThreads()) +
                 " threads (shadow rays to the first light)",
             {"scene", "rays", "mode", "Mrays/s", "median ms", "agree"});
  std::vector<FrameCase> cases;
  for (const std::string& name : o.scenes) {
    auto scene = loadNamedScene(o.scenesDir, name);
    std::cout << kSection << ": " << name << "..." << std::endl;
    compareStructures(ctx, name, *scene, builds, rays);
    cases.push_back(
        {name, scene, sceneCamera(*scene), {640, 480}, ctx.maxThreads(), {{"type", "frame"}}});
  }
  builds.print(std::cout);
  rays.print(std::cout);
  Table frames("accel: Renderer::render with each structure", caseColumns());
  runCases(ctx, kSection, frames, cases, accelVariants());
  frames.print(std::cout);
}

}  // namespace paprsek::bench
