// Section "subsample": adaptive subsampling (thesis 3.2.1) on the thesis
// scenes: frame time and intersection tests against the grid size (the
// thesis's table 4.3), fps by pixel size with and without subsampling
// (tables 4.1 and 4.2), and what the thesis did not measure: quality
// against the full-quality render (PSNR, SSIM, pixels identical, objects
// missed) for every grid size and fill mode.

#include <algorithm>
#include <iostream>

#include "frame_runner.h"
#include "grid/reconstruct.h"
#include "render/core/renderer.h"
#include "render/subsample/missed_objects.h"
#include "render/subsample/quality.h"
#include "render/subsample/texture_table.h"
#include "scene_gen.h"
#include "sections/sections.h"

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "subsample";
const char* const kThesisScenes[] = {"spheres", "mirrors", "textured"};
const std::pair<int, int> kGrids[] = {{20, 15}, {40, 30}, {80, 60}, {160, 120}, {320, 240}};

// Splits allowed when a variant asks for cells down to one pixel: more than
// any grid of the section has levels above the pixel.
constexpr int kToThePixel = SubsampleSettings::kMaxGridDepth;

/// The colour thresholds of a variant: the split's and the edge cells'.
struct Contrasts {
  float split = SubsampleSettings{}.contrast;
  float edge = SubsampleSettings{}.edgeContrast;
};
constexpr Contrasts kIdsOnly{0, 0};  // the thesis's cell test

std::function<void(RenderSettings&)> gridTweak(int w, int h, UniformFill fill, Contrasts contrasts,
                                               int scale = 1,
                                               int depth = SubsampleSettings{}.depth) {
  return [=](RenderSettings& s) {
    s.subsample.enabled = true;
    s.subsample.gridWidth = w, s.subsample.gridHeight = h;
    s.subsample.depth = depth;
    s.subsample.fill = fill;
    s.subsample.contrast = contrasts.split;
    s.subsample.edgeContrast = contrasts.edge;
    s.scale = scale;
  };
}

std::vector<Variant> subsampleVariants() {
  std::vector<Variant> v{{"full quality", nullptr}};
  const Contrasts defaults;
  for (auto [w, h] : kGrids) {
    const std::string g = std::to_string(w) + "x" + std::to_string(h);
    v.push_back({g + " interpolate", gridTweak(w, h, UniformFill::Interpolate, defaults)});
    v.push_back({g + " interpolate ids-only", gridTweak(w, h, UniformFill::Interpolate, kIdsOnly)});
    v.push_back({g + " exact", gridTweak(w, h, UniformFill::Exact, defaults)});
  }
  // As grid mode streams it: the viewer fills the cells (thesis 3.2.2).
  v.push_back({"80x60 interpolate grid only", [defaults](RenderSettings& s) {
                 gridTweak(80, 60, UniformFill::Interpolate, defaults)(s);
                 s.subsample.gridOnly = true;
               }});
  // Every edge cell traced, as the thesis did, beside the default's blending.
  v.push_back({"80x60 interpolate edges traced",
               gridTweak(80, 60, UniformFill::Interpolate, {defaults.split, 0})});
  // The default depth beside cells split down to the pixel (the exact-fill target's).
  for (UniformFill fill : {UniformFill::Interpolate, UniformFill::Exact})
    v.push_back({std::string("80x60 ") + (fill == UniformFill::Exact ? "exact" : "interpolate") +
                     " to the pixel",
                 gridTweak(80, 60, fill, defaults, 1, kToThePixel)});
  for (int scale : {2, 4}) {
    const std::string k = "pixel " + std::to_string(scale) + "x" + std::to_string(scale);
    v.push_back({k, [scale](RenderSettings& s) { s.scale = scale; }});
    for (auto [w, h] : {kGrids[0], kGrids[2]})
      v.push_back({k + " + " + std::to_string(w) + "x" + std::to_string(h) + " interpolate",
                   gridTweak(w, h, UniformFill::Interpolate, defaults, scale)});
  }
  return v;
}

struct Quality {
  double psnr = 0, ssim = 0, identical = 0;
  size_t missed = 0;
};

/// One frame of the variant beside the full-quality frame of the case.
Quality measureQuality(Context& ctx, const FrameCase& c, const Variant& v, const Image8& full,
                       const std::vector<int32_t>& fullIds) {
  FrameRequest request{c.camera, baseSettings(c), 0};
  if (v.tweak) v.tweak(request.settings);
  Renderer renderer(c.scene);
  FrameBuffers out;
  renderer.render(request, out, ctx.pool(c.threads));
  if (request.settings.subsample.gridOnly) {
    // The picture the viewer makes of the grid.
    const TextureTable textures(*c.scene);
    grid::reconstruct(out.grid, &textures, out.image.pixels);
  }
  Quality q{psnr(out.image, full), ssim(out.image, full), fractionWithin(out.image, full, 1), 0};
  if (request.settings.subsample.enabled && request.settings.scale == 1) {
    const Subsampler& s = renderer.subsampler();
    q.missed = missedObjects(fullIds, out.grid, [&](uint32_t i) { return s.sampleObject(i); });
  }
  return q;
}

void reportCase(Context& ctx, Table& table, const FrameCase& c,
                const std::vector<FrameResult>& results, const std::vector<Variant>& variants) {
  FrameRequest request{c.camera, baseSettings(c), 0};
  Renderer renderer(c.scene);
  FrameBuffers full;
  renderer.render(request, full, ctx.pool(c.threads));
  const std::vector<int32_t> ids = renderer.objectIds(request, ctx.pool(c.threads));
  const double fullMs = results.front().medianMs;
  for (size_t i = 0; i < results.size(); ++i) {
    const FrameResult& r = results[i];
    const Quality q = measureQuality(ctx, c, variants[i], full.image, ids);
    const std::optional<SubsampleStats>& sub = r.stats.subsample;
    table.addRow({c.label, std::to_string(c.size.width) + "x" + std::to_string(c.size.height),
                  r.variant, fixed(r.medianMs, 2), fixed(1000 / r.medianMs, 1),
                  ratio(fullMs, r.medianMs), sub ? std::to_string(sub->samples) : "-",
                  std::to_string(r.stats.counters.intersectionTests),
                  std::isinf(q.psnr) ? "inf" : fixed(q.psnr, 2), fixed(q.ssim, 4),
                  percent(q.identical), std::to_string(q.missed)});
    Json record = frameRecord(c, r);
    record.update({{"speedup", fullMs / r.medianMs},
                   {"psnr_db", std::isinf(q.psnr) ? 999.0 : q.psnr},
                   {"ssim", q.ssim},
                   {"pixels_within_1", q.identical},
                   {"objects_missed", q.missed},
                   {"samples", sub ? sub->samples : 0},
                   {"sample_ms", sub ? sub->sampleMs : 0.0},
                   {"split_ms", sub ? sub->splitMs : 0.0},
                   {"fill_ms", sub ? sub->fillMs : 0.0},
                   {"pixels_traced", sub ? sub->pixelsTraced : 0}});
    ctx.report().add(kSection, record);
  }
}

}  // namespace

void runSubsampleSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  std::vector<Size> sizes{{640, 480}};
  if (o.full) sizes.push_back({1280, 720});
  const std::vector<Variant> variants = chosenVariants(o, subsampleVariants());
  Table table("subsample: grid size, fill mode and pixel size against full quality (median frame)",
              {"case", "size", "variant", "median ms", "fps", "speed-up", "samples", "isect tests",
               "PSNR dB", "SSIM", "within 1/255", "missed"});
  for (Size size : sizes)
    for (const char* name : kThesisScenes) {
      if (std::find(o.scenes.begin(), o.scenes.end(), name) == o.scenes.end()) continue;
      auto scene = loadNamedScene(o.scenesDir, name);
      FrameCase c{name, scene, sceneCamera(*scene), size, ctx.maxThreads()};
      std::cout << kSection << ": " << name << " " << size.width << "x" << size.height << "\n";
      reportCase(ctx, table, c, measureVariants(ctx, c, variants), variants);
    }
  ctx.report().note(
      kSection,
      "Thesis (Pentium M, 640x480), table 4.3 fps by grid 20x15/40x30/80x60/160x120/"
      "320x240: scene 1 11/11/10/6/1, scene 2 23/23/19/8/2; table 4.1 software, 80x60, "
      "pixel 1x1/2x2/4x4: scene 1 8/14/23, scene 2 14/22/27; table 4.2 (no "
      "subsampling): scene 1 0/1/5, scene 2 0/1/6.");
  table.print(std::cout);
}

}  // namespace paprsek::bench
