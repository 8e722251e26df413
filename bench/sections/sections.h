#pragma once
// The benchmark's sections; main.cpp runs the ones the flags choose, in
// this order.

#include <span>

#include "context.h"

namespace paprsek::bench {

struct Section {
  const char* name;
  const char* what;
  void (*run)(Context&);
};

void runMeshSection(Context& ctx);        // mesh.cpp
void runScenesSection(Context& ctx);      // scenes.cpp
void runTechniquesSection(Context& ctx);  // techniques.cpp
void runPrimaryRaysTable(Context& ctx);   // techniques_primary.cpp, part of "techniques"
void runLightsSection(Context& ctx);      // lights.cpp
void runAccelSection(Context& ctx);       // accel.cpp
void runObjectsSection(Context& ctx);     // objects.cpp
void runSubsampleSection(Context& ctx);   // subsample.cpp

inline constexpr Section kSections[] = {
    {"mesh", "the same rays through our tracer and Embree, on a scanned and a generated mesh",
     runMeshSection},
    {"scenes", "frame time and Mrays/s of the shipped scenes through Renderer::render",
     runScenesSection},
    {"techniques", "each technique on and off, per thesis scene", runTechniquesSection},
    {"lights", "fps against the number of lights, scene 2's room (thesis graph 4.2)",
     runLightsSection},
    {"accel", "BVH against KD-tree: build and trace on every scene", runAccelSection},
    {"objects", "frame time against object count, 1k to 1M spheres", runObjectsSection},
    {"subsample", "adaptive subsampling: grid size, fill mode and pixel size against full quality",
     runSubsampleSection},
};

}  // namespace paprsek::bench
