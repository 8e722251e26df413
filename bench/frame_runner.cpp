#include "frame_runner.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "render/core/renderer.h"
#include "timing.h"

namespace paprsek::bench {
namespace {

struct Lane {
  ThreadPool& pool;  // the case's
  Renderer renderer;
  FrameRequest request;
  FrameBuffers buffers;
  std::vector<double> ms;
  FrameResult result;
};

std::string sizeText(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

FrameStats renderOnce(Lane& lane) {
  FrameStats stats = lane.renderer.render(lane.request, lane.buffers, lane.pool);
  if (stats.cancelled) throw std::runtime_error("frame cancelled unexpectedly");
  return stats;
}

}  // namespace

RenderSettings baseSettings(const FrameCase& c) {
  RenderSettings s;
  s.width = c.size.width, s.height = c.size.height;
  s.maxDepth = std::clamp(c.scene->maxDepth, 0, RenderSettings::kMaxDepth);
  return s;
}

std::vector<std::vector<FrameResult>> measureInTurn(Context& ctx,
                                                    const std::vector<FrameCase>& cases,
                                                    const std::vector<Variant>& variants) {
  std::vector<std::unique_ptr<Lane>> lanes;  // case by case, variant by variant
  for (const FrameCase& c : cases)
    for (const Variant& v : variants) {
      FrameRequest request{c.camera, baseSettings(c), 0};
      if (v.tweak) v.tweak(request.settings);
      if (auto error = request.settings.validate())
        throw std::runtime_error("variant '" + v.label + "': " + *error);
      lanes.push_back(std::make_unique<Lane>(
          Lane{ctx.pool(c.threads), Renderer(c.scene), request, {}, {}, {}}));
      lanes.back()->result.variant = v.label;
    }
  double round = 0;  // one frame of every lane
  for (auto& lane : lanes) {
    auto start = Clock::now();
    lane->result.stats = renderOnce(*lane);
    lane->result.firstMs = msSince(start);
    round += lane->result.firstMs;
  }
  const int frames = std::clamp(
      int(ctx.options().caseBudgetSeconds * 1000 * double(cases.size()) / std::max(round, 1e-3)), 1,
      ctx.options().frames);
  for (int f = 0; f < frames; ++f)
    for (auto& lane : lanes) {
      auto start = Clock::now();
      lane->result.stats = renderOnce(*lane);
      lane->ms.push_back(msSince(start));
    }
  std::vector<std::vector<FrameResult>> results(cases.size());
  for (size_t i = 0; i < lanes.size(); ++i) {
    Lane& lane = *lanes[i];
    lane.result.frames = frames;
    lane.result.medianMs = median(lane.ms);
    results[i / variants.size()].push_back(lane.result);
  }
  return results;
}

std::vector<FrameResult> measureVariants(Context& ctx, const FrameCase& c,
                                         const std::vector<Variant>& variants) {
  return measureInTurn(ctx, {c}, variants).front();
}

double mraysPerSecond(uint64_t rays, double ms) { return ms > 0 ? double(rays) / ms / 1000 : 0; }

std::vector<std::string> caseColumns() {
  return {"case",      "size", "thr",       "variant",     "frames",    "first ms",
          "median ms", "fps",  "prim Mr/s", "shadow Mr/s", "refl Mr/s", "total Mr/s"};
}

std::vector<std::string> caseCells(const FrameCase& c, const FrameResult& r) {
  const TraceCounters& n = r.stats.counters;
  double ms = r.medianMs;
  return {c.label,
          sizeText(c.size),
          std::to_string(c.threads),
          r.variant,
          std::to_string(r.frames),
          fixed(r.firstMs, 1),
          fixed(ms, 1),
          fixed(1000 / ms, 2),
          fixed(mraysPerSecond(n.primaryRays, ms), 2),
          fixed(mraysPerSecond(n.shadowRays, ms), 2),
          fixed(mraysPerSecond(n.reflectionRays + n.refractionRays, ms), 2),
          fixed(mraysPerSecond(n.totalRays(), ms), 2)};
}

Json frameRecord(const FrameCase& c, const FrameResult& r) {
  const TraceCounters& n = r.stats.counters;
  Json record = {{"case", c.label},
                 {"width", c.size.width},
                 {"height", c.size.height},
                 {"threads", c.threads},
                 {"variant", r.variant},
                 {"frames", r.frames},
                 {"first_ms", r.firstMs},
                 {"median_ms", r.medianMs},
                 {"fps", 1000 / r.medianMs},
                 {"rays",
                  {{"primary", n.primaryRays},
                   {"shadow", n.shadowRays},
                   {"reflection", n.reflectionRays},
                   {"refraction", n.refractionRays}}},
                 {"intersection_tests", n.intersectionTests},
                 {"precompute_ms", r.stats.precomputeMs},
                 {"mrays_total", mraysPerSecond(n.totalRays(), r.medianMs)}};
  record.update(c.extra);
  return record;
}

std::vector<Variant> chosenVariants(const BenchOptions& o, const std::vector<Variant>& variants) {
  if (o.variants.empty()) return variants;
  std::vector<Variant> chosen;
  for (size_t i = 0; i < variants.size(); ++i)
    if (i == 0 ||
        std::find(o.variants.begin(), o.variants.end(), variants[i].label) != o.variants.end())
      chosen.push_back(variants[i]);
  return chosen;
}

namespace {

void addRows(Context& ctx, const std::string& section, Table& table, const FrameCase& c,
             const std::vector<FrameResult>& results) {
  for (const FrameResult& r : results) {
    table.addRow(caseCells(c, r));
    ctx.report().add(section, frameRecord(c, r));
  }
}

}  // namespace

std::vector<std::vector<FrameResult>> runCasesInTurn(Context& ctx, const std::string& section,
                                                     Table& table,
                                                     const std::vector<FrameCase>& cases,
                                                     const std::vector<Variant>& offered) {
  std::cout << section << ": " << cases.size() << " cases in turn..." << std::endl;
  std::vector<std::vector<FrameResult>> all =
      measureInTurn(ctx, cases, chosenVariants(ctx.options(), offered));
  for (size_t i = 0; i < cases.size(); ++i) addRows(ctx, section, table, cases[i], all[i]);
  return all;
}

std::vector<std::vector<FrameResult>> runCases(Context& ctx, const std::string& section,
                                               Table& table, const std::vector<FrameCase>& cases,
                                               const std::vector<Variant>& offered) {
  const std::vector<Variant> variants = chosenVariants(ctx.options(), offered);
  std::vector<std::vector<FrameResult>> all;
  for (const FrameCase& c : cases) {
    std::cout << section << ": " << c.label << " " << sizeText(c.size) << ", " << c.threads
              << " thread(s)..." << std::endl;
    all.push_back(measureVariants(ctx, c, variants));
    addRows(ctx, section, table, c, all.back());
  }
  return all;
}

}  // namespace paprsek::bench
