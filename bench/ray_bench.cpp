#include "ray_bench.h"

#include "timing.h"

namespace paprsek::bench {

Streams primaryStreams(const Camera& camera, Size size) {
  return {primaryRays(camera, size.width, size.height, {4, 4}),
          primaryRays(camera, size.width, size.height, {4, 2})};
}

Streams shadowStreams(const Streams& primary, std::span<const float> hitT, Vec3 light,
                      float epsilon) {
  return {shadowRays(primary.x16, hitT, light, epsilon),
          shadowRays(primary.x8, hitT, light, epsilon)};
}

TraceAnswers answersOf(const TracerMode& mode, Query query, const Streams& streams,
                       ThreadPool& pool) {
  TraceAnswers answers;
  runQuery(mode, query, streams.forLanes(mode.lanes()), pool, answers);
  return answers;
}

std::vector<ModeRun> timeModes(Context& ctx, const TracerModes& modes, Query query,
                               const Streams& streams, int threads, const TraceAnswers& baseline,
                               float distanceTolerance) {
  ThreadPool& pool = ctx.pool(threads);
  std::vector<TraceAnswers> answers(modes.size());
  std::vector<std::function<void()>> runs;
  for (size_t i = 0; i < modes.size(); ++i)
    runs.push_back([&, i] {
      runQuery(*modes[i], query, streams.forLanes(modes[i]->lanes()), pool, answers[i]);
    });
  auto ms = timeInterleaved(ctx.options().reps, runs);
  std::vector<ModeRun> result;
  for (size_t i = 0; i < modes.size(); ++i) {
    const RayStream& rays = streams.forLanes(modes[i]->lanes());
    ModeRun r{modes[i]->name(), rays.activeCount(), ms[i], median(ms[i]), 0, 1};
    r.mrays = double(r.rays) / r.medianMs / 1000;
    r.agreement = agreement(query, rays, answers[i], baseline, distanceTolerance);
    result.push_back(std::move(r));
  }
  return result;
}

SceneRuns primaryAndShadow(Context& ctx, const TracerModes& modes, const TracerMode& baseline,
                           const Camera& camera, Size size, Vec3 light, float shadowEpsilon,
                           float distanceTolerance, int threads) {
  ThreadPool& pool = ctx.pool(threads);
  SceneRuns runs;
  Streams primary = primaryStreams(camera, size);
  TraceAnswers base = answersOf(baseline, Query::Nearest, primary, pool);
  runs.primary = timeModes(ctx, modes, Query::Nearest, primary, threads, base, distanceTolerance);
  Streams shadow = shadowStreams(primary, base.hitT, light, shadowEpsilon);
  base = answersOf(baseline, Query::Any, shadow, pool);
  runs.shadow = timeModes(ctx, modes, Query::Any, shadow, threads, base);
  return runs;
}

Json runRecord(const ModeRun& run, Query query, int threads) {
  return {{"rays", query == Query::Nearest ? "primary" : "shadow"},
          {"threads", threads},
          {"mode", run.mode},
          {"ray_count", run.rays},
          {"ms", run.ms},
          {"median_ms", run.medianMs},
          {"mrays", run.mrays},
          {"agreement", run.agreement}};
}

void checkAgreement(Context& ctx, const std::string& section, const std::string& what,
                    const std::vector<ModeRun>& runs, const std::string& baseline) {
  for (const ModeRun& r : runs)
    if (r.agreement < kMinAgreement)
      ctx.fail(section, what + ": " + r.mode + " agrees with " + baseline + " on only " +
                            percent(r.agreement) + " of rays (need " + percent(kMinAgreement) +
                            ")");
}

}  // namespace paprsek::bench
