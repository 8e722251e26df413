#include "tracer_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paprsek::bench {
namespace {

// Packets per task: about a thousand rays, enough to make scheduling cost
// nothing, few enough to keep two threads evenly loaded.
constexpr size_t kPacketsPerTask = 64;

}  // namespace

void runQuery(const TracerMode& mode, Query query, const RayStream& rays, ThreadPool& pool,
              TraceAnswers& answers) {
  if (query == Query::Nearest)
    answers.hitT.assign(size_t(rays.pixels), std::numeric_limits<float>::infinity());
  else
    answers.occluded.assign(size_t(rays.pixels), 0);
  size_t packets = rays.packetCount();
  size_t tasks = (packets + kPacketsPerTask - 1) / kPacketsPerTask;
  pool.parallelFor(tasks, [&](size_t task) {
    size_t first = task * kPacketsPerTask, last = std::min(packets, first + kPacketsPerTask);
    if (query == Query::Nearest)
      mode.intersect(rays, first, last, answers.hitT.data());
    else
      mode.occluded(rays, first, last, answers.occluded.data());
  });
}

namespace {

bool sameNearest(float a, float b, float tolerance) {
  if (std::isfinite(a) != std::isfinite(b)) return false;
  return tolerance <= 0 || !std::isfinite(a) || std::fabs(a - b) <= tolerance * std::max(1.0f, a);
}

}  // namespace

double agreement(Query query, const RayStream& rays, const TraceAnswers& a, const TraceAnswers& b,
                 float distanceTolerance) {
  size_t active = 0, same = 0;
  for (int32_t p : rays.pixel) {
    if (p < 0) continue;
    ++active;
    size_t i = size_t(p);
    if (query == Query::Nearest)
      same += sameNearest(a.hitT[i], b.hitT[i], distanceTolerance);
    else
      same += a.occluded[i] == b.occluded[i];
  }
  return active ? double(same) / double(active) : 1.0;
}

}  // namespace paprsek::bench
