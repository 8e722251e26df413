#pragma once
// Timing tracer modes on the same rays, side by side, with each mode's
// answers checked against a baseline mode. Used by the mesh, accel and
// objects sections.

#include <span>
#include <string>
#include <vector>

#include "context.h"
#include "options.h"
#include "tracer_mode.h"

namespace paprsek::bench {

/// One query's rays in both layouts: 4x4 blocks (16 lanes, and single rays
/// in coherent order) and 4x2 blocks (8 lanes).
struct Streams {
  RayStream x16, x8;
  const RayStream& forLanes(int lanes) const { return lanes == 8 ? x8 : x16; }
};

Streams primaryStreams(const Camera& camera, Size size);
/// Shadow rays from the hits in `hitT` (per pixel) towards `light`.
Streams shadowStreams(const Streams& primary, std::span<const float> hitT, Vec3 light,
                      float epsilon);

struct ModeRun {
  std::string mode;
  size_t rays = 0;         // active rays per run
  std::vector<double> ms;  // every timed run
  double medianMs = 0;
  double mrays = 0;
  double agreement = 1;  // with the baseline mode, hit or miss
};

/// One mode's answers for all of `streams` (untimed): a baseline to check against.
TraceAnswers answersOf(const TracerMode& mode, Query query, const Streams& streams,
                       ThreadPool& pool);

/// Times every mode over `streams` on `threads` threads (interleaved, after
/// a warm-up) and checks each mode's answers against `baseline` (see
/// agreement() for the tolerance).
std::vector<ModeRun> timeModes(Context& ctx, const TracerModes& modes, Query query,
                               const Streams& streams, int threads, const TraceAnswers& baseline,
                               float distanceTolerance = 0);

struct SceneRuns {
  std::vector<ModeRun> primary, shadow;
};

/// Primary rays from `camera`, then shadow rays from the baseline's hits to
/// `light`: every mode timed on `threads` threads, checked against
/// `baseline` (answered once, untimed).
SceneRuns primaryAndShadow(Context& ctx, const TracerModes& modes, const TracerMode& baseline,
                           const Camera& camera, Size size, Vec3 light, float shadowEpsilon,
                           float distanceTolerance, int threads);

/// A ModeRun as a JSON record (the caller adds what was measured).
Json runRecord(const ModeRun& run, Query query, int threads);

/// Fails the run (ctx.fail) for every mode below kMinAgreement.
void checkAgreement(Context& ctx, const std::string& section, const std::string& what,
                    const std::vector<ModeRun>& runs, const std::string& baseline);

}  // namespace paprsek::bench
