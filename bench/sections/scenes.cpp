// Section "scenes": frame time and Mrays/s by kind of ray for the shipped
// scenes, at each size and thread count, through Renderer::render.

#include <iostream>

#include "frame_runner.h"
#include "scene_gen.h"
#include "sections/sections.h"

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "scenes";

// ---------------------------------------------------------------------------
// SETTINGS PLUG-IN (scenes): the renderer as it ships (default settings).
// Technique comparisons live in the techniques section; add a variant here
// only for something every scene and size should show side by side.
// ---------------------------------------------------------------------------
std::vector<Variant> sceneVariants() { return {{"default", nullptr}}; }

}  // namespace

void runScenesSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  std::vector<FrameCase> cases;
  for (const std::string& name : o.scenes) {
    auto scene = loadNamedScene(o.scenesDir, name);
    for (Size size : o.sceneSizes)
      for (int threads : o.threads)
        cases.push_back({name, scene, sceneCamera(*scene), size, threads});
  }
  Table table("scenes: Renderer::render, median frame (Mr/s: that kind's rays per frame time)",
              caseColumns());
  runCases(ctx, kSection, table, cases, sceneVariants());
  table.print(std::cout);
}

}  // namespace paprsek::bench
