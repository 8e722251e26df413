#pragma once
// One way of answering ray queries (our tracer single-ray or in packets,
// the reference tracer, Embree), run over the same ray streams so that the
// modes can be timed side by side and checked against each other.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rays.h"
#include "render/core/thread_pool.h"

namespace paprsek::bench {

class TracerMode {
 public:
  virtual ~TracerMode() = default;
  virtual std::string name() const = 0;
  /// Rays per query: 1 (any stream layout), or the packet width, which
  /// must equal the stream's lanes.
  virtual int lanes() const = 0;
  /// Nearest hits of packets [first, last): hitT[pixel] = distance, or
  /// infinity for a miss.
  virtual void intersect(const RayStream& rays, size_t first, size_t last, float* hitT) const = 0;
  /// Any hits of packets [first, last): occluded[pixel] = 1 or 0.
  virtual void occluded(const RayStream& rays, size_t first, size_t last,
                        uint8_t* occluded) const = 0;
};

using TracerModes = std::vector<std::unique_ptr<TracerMode>>;

/// Per-pixel answers of one mode.
struct TraceAnswers {
  std::vector<float> hitT;
  std::vector<uint8_t> occluded;
};

enum class Query { Nearest, Any };

/// Runs `mode` over all of `rays` on `pool` (chunks of packets as tasks),
/// writing into `answers` (sized to the stream's pixels).
void runQuery(const TracerMode& mode, Query query, const RayStream& rays, ThreadPool& pool,
              TraceAnswers& answers);

/// Fraction of the active rays of `rays` on which a and b agree: hit or
/// miss alike and, for nearest hits when `distanceTolerance` > 0, hit
/// distances within that fraction of the distance (a scene with a floor
/// behind everything needs it: every ray hits something).
double agreement(Query query, const RayStream& rays, const TraceAnswers& a, const TraceAnswers& b,
                 float distanceTolerance = 0);

}  // namespace paprsek::bench
