#pragma once
// Frames through Renderer::render, the entry point every consumer uses.
// A renderer section is a list of cases (scene, camera, size, threads)
// and a list of variants (a label and a settings tweak); every variant of
// a case is measured in the same run, frames taken in turn, so the
// comparison is one table.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "context.h"
#include "render/core/frame.h"
#include "render/scene/scene.h"

namespace paprsek::bench {

struct Variant {
  std::string label;
  std::function<void(RenderSettings&)> tweak;  // applied to the case's settings
};

struct FrameCase {
  std::string label;  // e.g. the scene's name
  std::shared_ptr<const Scene> scene;
  Camera camera;
  Size size;
  int threads = 1;
  Json extra = Json::object();  // fields added to each record (e.g. the light count)
};

struct FrameResult {
  std::string variant;
  int frames = 0;       // timed frames (fewer than asked when frames are slow)
  double firstMs = 0;   // the first frame, which also builds the per-scene structures
  double medianMs = 0;  // of the timed frames, build excluded
  FrameStats stats;     // of the last frame: rays by kind, stage times
};

/// The settings a case renders with before its variant's tweak: the case's
/// size, the scene's recursion depth, everything else default.
RenderSettings baseSettings(const FrameCase& c);

/// One warm-up frame per variant (reported as firstMs), then up to
/// options.frames rounds of one frame per variant, fewer when a frame is so
/// slow that the case would pass options.caseBudgetSeconds.
std::vector<FrameResult> measureVariants(Context& ctx, const FrameCase& c,
                                         const std::vector<Variant>& variants);

/// measureVariants over several cases at once: the rounds take one frame
/// of every variant of every case, so that a change of the machine's speed
/// during the run falls on all of them alike (their ratios are the point).
/// The frame budget is the cases' together. Results by case, then variant.
std::vector<std::vector<FrameResult>> measureInTurn(Context& ctx,
                                                    const std::vector<FrameCase>& cases,
                                                    const std::vector<Variant>& variants);

/// The variants --variants names, and the first one, the base of the comparison.
std::vector<Variant> chosenVariants(const BenchOptions& o, const std::vector<Variant>& variants);

/// Mrays/s of one kind of ray in a frame (the kind's count over the whole
/// frame time: a share of the throughput, not that kind's own speed).
double mraysPerSecond(uint64_t rays, double ms);

/// Table columns: case, size, threads, variant, then the figures.
std::vector<std::string> caseColumns();
std::vector<std::string> caseCells(const FrameCase& c, const FrameResult& r);
Json frameRecord(const FrameCase& c, const FrameResult& r);

/// Measures every case with every variant, printing progress; one table row
/// and one record in `section` per (case, variant). Returns the results by case.
std::vector<std::vector<FrameResult>> runCases(Context& ctx, const std::string& section,
                                               Table& table, const std::vector<FrameCase>& cases,
                                               const std::vector<Variant>& variants);

/// runCases measuring the cases in turn (measureInTurn).
std::vector<std::vector<FrameResult>> runCasesInTurn(Context& ctx, const std::string& section,
                                                     Table& table,
                                                     const std::vector<FrameCase>& cases,
                                                     const std::vector<Variant>& variants);

}  // namespace paprsek::bench
