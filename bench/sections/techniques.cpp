// Section "techniques": each technique of thesis 3.1 on and off, one at a
// time, on each thesis scene (1: spheres, 2: mirrors, 3: textured), every
// pixel traced, at the largest thread count; then the primary-ray
// techniques on primary rays alone (techniques_primary.cpp).

#include <iostream>

#include "frame_runner.h"
#include "scene_gen.h"
#include "sections/sections.h"

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "techniques";
const char* const kThesisScenes[] = {"spheres", "mirrors", "textured"};

// One variant per technique switched off (or, for the shadow cache, which
// is off by default, on) or changed, the rest left at their defaults.
std::vector<Variant> techniqueVariants() {
  return {
      {"all on (default)", nullptr},
      {"no precompute", [](RenderSettings& s) { s.precompute = false; }},
      {"no eye at origin", [](RenderSettings& s) { s.eyeAtOrigin = false; }},
      {"no screen bounds", [](RenderSettings& s) { s.screenBounds = false; }},
      {"none of these three",
       [](RenderSettings& s) { s.precompute = s.eyeAtOrigin = s.screenBounds = false; }},
      {"shadow cache on", [](RenderSettings& s) { s.shadowCache = true; }},
      {"no shadow volumes", [](RenderSettings& s) { s.shadowVolumes = false; }},
      {"no light buffers", [](RenderSettings& s) { s.lightBuffers = false; }},
      {"KD-tree", [](RenderSettings& s) { s.accel = AccelKind::KdTree; }},
      {"packets x8", [](RenderSettings& s) { s.packetWidth = 8; }},
      {"packets x4", [](RenderSettings& s) { s.packetWidth = 4; }},
      {"single rays", [](RenderSettings& s) { s.packetWidth = 1; }},
      {"reference tracer", [](RenderSettings& s) { s.tracer = TracerKind::Reference; }},
  };
}

}  // namespace

void runTechniquesSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  Size size = o.full ? Size{1280, 720} : Size{640, 480};
  std::vector<FrameCase> cases;
  for (const char* name : kThesisScenes) {
    auto scene = loadNamedScene(o.scenesDir, name);
    cases.push_back({name, scene, sceneCamera(*scene), size, ctx.maxThreads()});
  }
  Table table("techniques: each off in turn (median frame)", caseColumns());
  runCases(ctx, kSection, table, cases, techniqueVariants());
  table.print(std::cout);
  runPrimaryRaysTable(ctx);
}

}  // namespace paprsek::bench
