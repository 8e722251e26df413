#pragma once

#include <cstdint>

namespace paprsek {

/// Counters a tracing thread bumps while it works; summed into the frame's
/// statistics once per tile, so the per-ray path never shares a cache line.
struct TraceCounters {
  uint64_t primaryRays = 0;
  uint64_t shadowRays = 0;
  uint64_t reflectionRays = 0;
  uint64_t refractionRays = 0;
  uint64_t intersectionTests = 0;  // ray-primitive tests (objects, triangles)

  TraceCounters& operator+=(const TraceCounters& o) {
    primaryRays += o.primaryRays;
    shadowRays += o.shadowRays;
    reflectionRays += o.reflectionRays;
    refractionRays += o.refractionRays;
    intersectionTests += o.intersectionTests;
    return *this;
  }
  uint64_t totalRays() const { return primaryRays + shadowRays + reflectionRays + refractionRays; }
};

}  // namespace paprsek
