#pragma once
// What one paprsek-bench run measures: parsed once in main.cpp, read by
// every section. The defaults are the short run; --full sets the run the
// documentation is generated from.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/math/vec.h"

namespace paprsek::bench {

struct Size {
  int width = 0;
  int height = 0;
};

struct BenchOptions {
  bool full = false;
  int reps = 5;                  // timed repetitions per ray measurement (median)
  int frames = 3;                // timed frames per renderer measurement (median)
  double caseBudgetSeconds = 8;  // renderer cases: fewer frames when one frame is slower
  std::vector<int> threads{1, 2};
  std::string scenesDir;  // holds spheres.json, mirrors.json, ...

  // mesh: the same rays through our tracer and Embree
  std::string meshFile;                         // empty: the bunny when installed
  std::optional<std::array<float, 10>> camera;  // ex,ey,ez,tx,ty,tz,ux,uy,uz,fov
  std::optional<Vec3> light;
  Size meshSize{1280, 720};
  size_t generatedTriangles = size_t(1) << 20;
  size_t referenceMaxTriangles = 100000;  // the linear reference tracer only on meshes this small
  std::string embreeQuality = "medium";   // low | medium | high (rtcSetSceneBuildQuality)

  // renderer sections
  std::vector<std::string> scenes{"spheres", "mirrors", "textured", "mesh"};
  std::vector<Size> sceneSizes{{640, 480}, {1280, 720}};
  std::vector<int> lightCounts{1, 2, 4, 8};
  std::vector<size_t> objectCounts{1000, 10000, 100000};
  std::vector<std::string> variants;  // renderer sections: only these (and the first); empty: all
};

}  // namespace paprsek::bench
