// paprsek-render: renders a scene file to a PNG, headless.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "grid/reconstruct.h"
#include "render/core/renderer.h"
#include "render/scene/scene_loader.h"
#include "render/subsample/grid_export.h"
#include "render/subsample/missed_objects.h"
#include "render/subsample/quality.h"
#include "render/subsample/texture_bake.h"
#include "render/texture/image_io.h"

namespace {

using namespace paprsek;

struct Options {
  std::string scene;
  std::string output;
  std::string size = "640x480";
  std::optional<int> depth;
  int aa = 1;
  std::string camera;
  double time = 0;
  int threads = 0;
  int repeat = 0;  // frames timed after the first
  bool stats = false;
  bool noShadows = false;
  bool noTextures = false;
  TracerKind tracer = TracerKind::Fast;
  AccelKind accel = AccelKind::Bvh;
  int packet = 16;
  RenderSettings techniques;  // the on/off switches of thesis 3.1
  int scale = 1;
  // Adaptive subsampling (thesis 3.2.1): on when --grid is given.
  std::string grid;
  SubsampleSettings subsample;
  bool gridOverlay = false;
  bool compareFull = false;
  std::string saveGrid;  // directory for the grid's files (grid_export.h)
  int bakeSide = kBakedTextureSide;
};

/// Parses "WxH"; throws CLI::ValidationError naming the flag.
std::pair<int, int> parseSize(const std::string& text, const std::string& flag = "--size") {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
    throw CLI::ValidationError(flag, "expected WIDTHxHEIGHT, e.g. 80x60, got '" + text + "'");
  return {w, h};
}

/// Parses "ex,ey,ez,tx,ty,tz,ux,uy,uz,fov" into a camera.
Camera parseCamera(const std::string& text) {
  std::vector<float> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    try {
      size_t used = 0;
      v.push_back(std::stof(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw CLI::ValidationError("--camera", "'" + item + "' is not a number");
    }
  }
  if (v.size() != 10)
    throw CLI::ValidationError(
        "--camera",
        "expected 10 numbers ex,ey,ez,tx,ty,tz,ux,uy,uz,fov, got " + std::to_string(v.size()));
  Vec3 eye{v[0], v[1], v[2]}, target{v[3], v[4], v[5]}, up{v[6], v[7], v[8]};
  if (auto error = Camera::lookAtError(eye, target, up, v[9]))
    throw CLI::ValidationError("--camera", *error);
  return *Camera::lookAt(eye, target, up, v[9]);
}

Camera sceneCamera(const Scene& scene) {
  const CameraSpec& c = scene.camera;
  if (auto error = Camera::lookAtError(c.eye, c.target, c.up, c.fovY))
    throw std::runtime_error(scene.sourcePath + ": " + *error);
  return *Camera::lookAt(c.eye, c.target, c.up, c.fovY);
}

/// Renders on a worker thread; after a second, shows progress on a terminal.
FrameStats renderWithProgress(Renderer& renderer, const FrameRequest& request, FrameBuffers& out,
                              ThreadPool& pool) {
  std::atomic<size_t> done{0};
  auto result = std::async(std::launch::async,
                           [&] { return renderer.render(request, out, pool, nullptr, &done); });
  size_t tiles = Renderer::tileCount(request.settings.width, request.settings.height);
  auto start = std::chrono::steady_clock::now();
  bool showed = false, terminal = isatty(STDERR_FILENO);
  while (result.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
    if (!terminal || std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) continue;
    std::fprintf(stderr, "\rrendering %3zu%%", done.load() * 100 / tiles);
    showed = true;
  }
  if (showed) std::fprintf(stderr, "\rrendering 100%%\n");
  return result.get();
}

/// --repeat: renders the frame `frames` times more and prints their median
/// time (the first frame builds the acceleration structures). Returns the
/// last frame's statistics.
FrameStats timeRepeats(Renderer& renderer, const FrameRequest& request, FrameBuffers& out,
                       ThreadPool& pool, int frames) {
  std::vector<double> ms;
  FrameStats stats;
  for (int i = 0; i < frames; ++i) {
    stats = renderer.render(request, out, pool);
    ms.push_back(stats.totalMs);
  }
  std::nth_element(ms.begin(), ms.begin() + ptrdiff_t(ms.size() / 2), ms.end());
  std::cout << "median of " << frames << " frames: " << ms[ms.size() / 2] << " ms\n";
  return stats;
}

/// --compare-full: the same frame at full quality, and how the subsampled
/// one compares with it.
void compareWithFull(Renderer& renderer, const FrameRequest& request, const FrameBuffers& sub,
                     const FrameStats& subStats, ThreadPool& pool) {
  FrameRequest full = request;
  full.settings.subsample.enabled = false;
  FrameBuffers fullOut;
  FrameStats fullStats = renderer.render(full, fullOut, pool);
  const Image8& a = request.settings.scale > 1 ? sub.traced : sub.image;
  const Image8& b = request.settings.scale > 1 ? fullOut.traced : fullOut.image;
  const Subsampler& sampler = renderer.subsampler();
  // objectIds renders nothing, so the subsampler still holds the grid's samples.
  size_t missed = missedObjects(renderer.objectIds(full, pool), sub.grid,
                                [&](uint32_t i) { return sampler.sampleObject(i); });
  std::cout << "compare with full quality:\n"
            << "  psnr_db " << psnr(a, b) << "\n  ssim " << ssim(a, b) << "\n  pixels_identical "
            << fractionWithin(a, b, 0) << "\n  pixels_within_1 " << fractionWithin(a, b, 1)
            << "\n  objects_missed " << missed << "\n  subsampled_ms " << subStats.totalMs
            << "\n  full_ms " << fullStats.totalMs << "\n  speedup "
            << fullStats.totalMs / subStats.totalMs << "\n";
}

int run(const Options& o) {
  auto scene = std::make_shared<const Scene>(loadScene(o.scene));
  FrameRequest request{o.camera.empty() ? sceneCamera(*scene) : parseCamera(o.camera), {}, o.time};
  RenderSettings& s = request.settings;
  std::tie(s.width, s.height) = parseSize(o.size);
  s.maxDepth = o.depth.value_or(scene->maxDepth);
  s.samplesPerAxis = o.aa;
  s.shadows = !o.noShadows;
  s.textures = !o.noTextures;
  s.tracer = o.tracer;
  s.accel = o.accel;
  s.packetWidth = o.packet;
  s.shadowCache = o.techniques.shadowCache;
  s.shadowVolumes = o.techniques.shadowVolumes;
  s.lightBuffers = o.techniques.lightBuffers;
  s.precompute = o.techniques.precompute;
  s.eyeAtOrigin = o.techniques.eyeAtOrigin;
  s.screenBounds = o.techniques.screenBounds;
  s.scale = o.scale;
  s.subsample = o.subsample;
  if (!o.grid.empty()) {
    s.subsample.enabled = true;
    std::tie(s.subsample.gridWidth, s.subsample.gridHeight) = parseSize(o.grid, "--grid");
  }
  if ((o.gridOverlay || o.compareFull || !o.saveGrid.empty()) && !s.subsample.enabled)
    throw CLI::ValidationError("--grid-overlay/--compare-full/--save-grid", "need --grid WxH");
  if (auto error = s.validate()) throw CLI::ValidationError("settings", *error);

  auto pool = makeThreadPool(o.threads);
  Renderer renderer(scene);
  FrameBuffers out;
  FrameStats stats = renderWithProgress(renderer, request, out, *pool);
  if (o.repeat > 0) stats = timeRepeats(renderer, request, out, *pool, o.repeat);
  if (!o.saveGrid.empty())
    saveGridFiles(o.saveGrid, out.grid, sceneTextureBitmaps(*scene, o.bakeSide));
  if (o.gridOverlay)
    grid::drawCellOutlines(out.grid, out.image.pixels.data(), out.image.width, out.image.height);
  writePng(o.output, out.image);
  if (o.stats)
    std::cout << stats.toJson() << "\n";
  else
    std::cout << o.output << "\n";
  if (o.compareFull) compareWithFull(renderer, request, out, stats, *pool);
  return 0;
}

/// The fast tracer's techniques, each "--NAME on|off" (thesis 3.1).
void addTechniqueOptions(CLI::App& app, Options& o) {
  RenderSettings& t = o.techniques;
  auto add = [&](const char* name, bool& field, const char* what) {
    app.add_option(name, field, std::string(what) + ": on or off")
        ->default_str(field ? "on" : "off");
  };
  add("--shadow-cache", t.shadowCache, "Test each light's last occluder first (3.1.5)");
  add("--shadow-volumes", t.shadowVolumes,
      "Skip occluders that cannot lie between light and point (3.1.5)");
  add("--light-buffers", t.lightBuffers,
      "Shadow rays among many spheres look them up in a light buffer per light");
  add("--precompute", t.precompute, "Per-primitive constants once per frame, not per test (3.1.1)");
  add("--eye-at-origin", t.eyeAtOrigin,
      "Primary packets with the eye at the origin, origin terms per frame (3.1.2)");
  add("--screen-bounds", t.screenBounds,
      "Primary packets test only the objects projected onto their tile (3.1.4)");
}

void addSubsampleOptions(CLI::App& app, Options& o) {
  SubsampleSettings& s = o.subsample;
  app.add_option("--scale", o.scale, "Pixel size: trace every Nth pixel and show it as N x N")
      ->check(CLI::IsMember({1, 2, 4}))
      ->capture_default_str();
  app.add_option("--grid", o.grid,
                 "Adaptive subsampling with a base grid of WxH cells, e.g. 80x60");
  app.add_option("--grid-depth", s.depth, "Splits allowed below a base cell")
      ->check(CLI::Range(0, SubsampleSettings::kMaxGridDepth))
      ->capture_default_str();
  app.add_option("--fill", s.fill,
                 "Uniform cells: exact (trace against their object) or interpolate")
      ->transform(CLI::CheckedTransformer(std::map<std::string, UniformFill>{
          {"exact", UniformFill::Exact}, {"interpolate", UniformFill::Interpolate}}))
      ->default_str("interpolate");
  app.add_option("--edge", s.edge, "Cells mixed at the depth limit: trace or fill (from a corner)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, EdgeFill>{{"trace", EdgeFill::Trace}, {"fill", EdgeFill::Fill}}))
      ->default_str("trace");
  app.add_flag("--edge-corner-objects", s.edgeCornerObjectsOnly,
               "Trace edge cells only against the objects seen at their corners");
  app.add_option("--contrast", s.contrast,
                 "Split cells whose corner colours differ by more than this (0: IDs only)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  app.add_option("--edge-contrast", s.edgeContrast,
                 "With interpolation, interpolate cells mixed at the depth limit whose corner "
                 "colours differ by at most this (0: never)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  app.add_flag("--grid-overlay", o.gridOverlay, "Draw the grid's cells over the image");
  app.add_flag("--compare-full", o.compareFull,
               "Also render at full quality and print PSNR, SSIM, objects missed and speed-up");
  app.add_option("--save-grid", o.saveGrid,
                 "Write the grid, its textures and its reconstruction into this directory");
  app.add_option("--bake-side", o.bakeSide,
                 "Texels a side of procedural textures baked for --save-grid")
      ->check(CLI::Range(1, grid::kMaxTextureSide))
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"paprsek-render: render a Paprsek scene file to a PNG image"};
  Options o;
  app.add_option("scene", o.scene, "Scene file (JSON, see docs/SCENES.md)")->required();
  app.add_option("-o,--output", o.output, "Output PNG file")->required();
  app.add_option("--size", o.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--depth", o.depth, "Reflection/refraction recursion depth (default: the scene's)")
      ->check(CLI::Range(0, RenderSettings::kMaxDepth));
  app.add_option("--aa", o.aa, "Anti-aliasing: N x N samples per pixel")
      ->check(CLI::Range(1, RenderSettings::kMaxSamplesPerAxis))
      ->capture_default_str();
  app.add_option("--camera", o.camera,
                 "Camera ex,ey,ez,tx,ty,tz,ux,uy,uz,fov (default: the scene's)");
  app.add_option("--time", o.time, "Animation time in seconds")->capture_default_str();
  app.add_option("--threads", o.threads, "Render threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.add_option("--repeat", o.repeat,
                 "Render N frames more after the first and print their median time "
                 "(the first builds the acceleration structures)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_flag("--stats", o.stats, "Print the frame statistics as JSON");
  app.add_flag("--no-shadows", o.noShadows, "Turn shadow rays off");
  app.add_flag("--no-textures", o.noTextures, "Turn textures off");
  app.add_option("--tracer", o.tracer, "reference (thesis chapter 2) or fast (chapter 3.1)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, TracerKind>{
          {"reference", TracerKind::Reference}, {"fast", TracerKind::Fast}}))
      ->default_str("fast");
  app.add_option("--accel", o.accel, "Fast tracer's acceleration structure: bvh or kdtree")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, AccelKind>{{"bvh", AccelKind::Bvh}, {"kdtree", AccelKind::KdTree}}))
      ->default_str("bvh");
  app.add_option("--packet", o.packet, "Rays per SIMD packet: 1 (single rays), 4, 8 or 16")
      ->check(CLI::IsMember({1, 4, 8, 16}))
      ->capture_default_str();
  addTechniqueOptions(app, o);
  addSubsampleOptions(app, o);
  try {
    app.parse(argc, argv);
    if (!std::isfinite(o.time)) throw CLI::ValidationError("--time", "must be a finite number");
    return run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "paprsek-render: " << e.what() << "\n";
    return 1;
  }
}
