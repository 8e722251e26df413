// Section "lights": fps against the number of lights (thesis graph 4.2),
// in scene 2's room with 1..8 lights made in code, with and without the
// shadow techniques.

#include <iostream>

#include "frame_runner.h"
#include "scene_gen.h"
#include "sections/sections.h"

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "lights";

// With and without the shadow techniques (the shadow cache is off by
// default, so "no shadow techniques" is the default without shadow
// volumes and light buffers). "shadow rays off" is the floor: no shadow
// work at all.
std::vector<Variant> lightVariants() {
  return {{"default", nullptr},
          {"no shadow techniques",
           [](RenderSettings& s) { s.shadowCache = s.shadowVolumes = s.lightBuffers = false; }},
          {"shadow rays off", [](RenderSettings& s) { s.shadows = false; }}};
}

}  // namespace

void runLightsSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  auto room = loadNamedScene(o.scenesDir, "mirrors");
  std::vector<FrameCase> cases;
  for (int lights : o.lightCounts) {
    FrameCase c{std::to_string(lights) + " lights",
                withLightRing(*room, lights),
                sceneCamera(*room),
                {640, 480},
                ctx.maxThreads()};
    c.extra = {{"lights", lights}};
    cases.push_back(std::move(c));
  }
  Table table("lights: scene 2's room, 640x480 (thesis graph 4.2)", caseColumns());
  runCases(ctx, kSection, table, cases, lightVariants());
  table.print(std::cout);
}

}  // namespace paprsek::bench
