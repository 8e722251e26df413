// paprsek-bench's command line: flags into BenchOptions and the chosen
// sections.

#include "cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>

#include "render/core/camera.h"
#include "render/core/settings.h"

namespace paprsek::bench {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::vector<float> numbers(const std::string& flag, const std::string& text, size_t count) {
  std::vector<float> v;
  for (const std::string& item : splitList(text)) {
    try {
      size_t used = 0;
      v.push_back(std::stof(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw CLI::ValidationError(flag, "'" + item + "' is not a number");
    }
  }
  if (v.size() != count)
    throw CLI::ValidationError(flag, "expected " + std::to_string(count) +
                                         " comma-separated numbers, got " +
                                         std::to_string(v.size()));
  return v;
}

Size parseSize(const std::string& flag, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0 || w > RenderSettings::kMaxDimension || h > RenderSettings::kMaxDimension)
    throw CLI::ValidationError(flag, "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
  return {w, h};
}

template <class T>
std::vector<T> positiveList(const std::string& flag, const std::string& text) {
  std::vector<T> values;
  for (const std::string& item : splitList(text)) {
    try {
      size_t used = 0;
      long long v = std::stoll(item, &used);
      if (used != item.size() || v <= 0) throw std::invalid_argument(item);
      values.push_back(T(v));
    } catch (const std::exception&) {
      throw CLI::ValidationError(flag, "'" + item + "' is not a positive whole number");
    }
  }
  if (values.empty()) throw CLI::ValidationError(flag, "empty list");
  return values;
}

/// The raw text of the list-valued flags, turned into options after parsing.
struct ListFlags {
  std::string sections, threads, camera, light, meshSize, scenes, sceneSizes, lights, objects,
      variants;
};

void applyLists(const ListFlags& f, BenchOptions& o) {
  if (!f.threads.empty()) o.threads = positiveList<int>("--threads", f.threads);
  if (!f.camera.empty()) {
    auto v = numbers("--camera", f.camera, 10);
    std::copy(v.begin(), v.end(), o.camera.emplace().begin());
    Vec3 eye{v[0], v[1], v[2]}, target{v[3], v[4], v[5]}, up{v[6], v[7], v[8]};
    if (auto error = Camera::lookAtError(eye, target, up, v[9]))
      throw CLI::ValidationError("--camera", *error);
  }
  if (!f.light.empty()) {
    auto v = numbers("--light", f.light, 3);
    o.light = Vec3{v[0], v[1], v[2]};
  }
  if (!f.meshSize.empty()) o.meshSize = parseSize("--size", f.meshSize);
  if (!f.scenes.empty()) o.scenes = splitList(f.scenes);
  if (!f.sceneSizes.empty()) {
    o.sceneSizes.clear();
    for (const std::string& s : splitList(f.sceneSizes))
      o.sceneSizes.push_back(parseSize("--scene-sizes", s));
  }
  if (!f.lights.empty()) o.lightCounts = positiveList<int>("--lights", f.lights);
  if (!f.objects.empty()) o.objectCounts = positiveList<size_t>("--objects", f.objects);
  o.variants = splitList(f.variants);
}

/// --full: the run docs/BENCHMARKS.md is made from, unless a flag says otherwise.
void applyFull(const CLI::App& app, BenchOptions& o) {
  if (!o.full) return;
  if (!app.count("--reps")) o.reps = 11;
  if (!app.count("--frames")) o.frames = 7;
  if (!app.count("--budget")) o.caseBudgetSeconds = 120;
  if (!app.count("--lights")) o.lightCounts = {1, 2, 3, 4, 5, 6, 7, 8};
  if (!app.count("--objects")) o.objectCounts = {1000, 10000, 100000, 1000000};
}

std::vector<const Section*> chosenSections(const std::string& text) {
  std::vector<const Section*> chosen;
  std::set<std::string> names;
  for (const std::string& n : splitList(text)) names.insert(n);
  for (const std::string& n : names) {
    bool known = false;
    for (const Section& s : kSections) known |= n == s.name;
    if (!known) throw CLI::ValidationError("--section", "unknown section '" + n + "' (see --list)");
  }
  for (const Section& s : kSections)
    if (names.empty() || names.count(s.name)) chosen.push_back(&s);
  return chosen;
}

void addFlags(CLI::App& app, Invocation& inv, ListFlags& f) {
  BenchOptions& o = inv.options;
  app.add_option("--section", f.sections,
                 "Sections to run, comma-separated (default: all; see --list)");
  app.add_flag("--full", o.full, "The long run the documentation is generated from");
  app.add_option("--json", inv.json, "Write the results as JSON to this file");
  app.add_option("--reps", o.reps, "Timed repetitions per ray measurement (median)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--frames", o.frames, "Timed frames per renderer measurement (median)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--budget", o.caseBudgetSeconds,
                 "Seconds per renderer case before taking fewer frames")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", f.threads, "Thread counts, comma-separated (default 1,2)");
  app.add_option("--mesh", o.meshFile,
                 "mesh: OBJ file (default: the Stanford bunny from glmark2-data)")
      ->check(CLI::ExistingFile);
  app.add_option("--camera", f.camera,
                 "mesh: camera ex,ey,ez,tx,ty,tz,ux,uy,uz,fov (default: framing the mesh)");
  app.add_option("--light", f.light, "mesh: light position x,y,z (default: above-front)");
  app.add_option("--size", f.meshSize, "mesh: image size WxH (default 1280x720)");
  app.add_option("--generated-triangles", o.generatedTriangles,
                 "mesh: triangles of the generated mesh (0: none; default 1048576)");
  app.add_option("--embree-quality", o.embreeQuality, "mesh: Embree build quality")
      ->check(CLI::IsMember({"low", "medium", "high"}));
  app.add_option("--scenes-dir", o.scenesDir, "Directory of the scene files")
      ->check(CLI::ExistingDirectory);
  app.add_option("--scenes", f.scenes,
                 "scenes/accel: scene names (default spheres,mirrors,textured,mesh); subsample: "
                 "those of the thesis scenes");
  app.add_option("--scene-sizes", f.sceneSizes, "scenes: sizes (default 640x480,1280x720)");
  app.add_option("--lights", f.lights, "lights: light counts (default 1,2,4,8; --full 1..8)");
  app.add_option("--objects", f.objects,
                 "objects: sphere counts (default 1000,10000,100000; --full to 1000000)");
  app.add_option("--variants", f.variants,
                 "Renderer sections: only these variants, comma-separated labels (the first "
                 "variant, the base of the comparison, always runs)");
}

}  // namespace

std::optional<int> parseCommandLine(int argc, char** argv, Invocation& inv) {
  CLI::App app{"paprsek-bench: the renderer against its baselines and against Embree"};
  inv.options.scenesDir = PAPRSEK_SCENES_DIR;
  ListFlags f;
  bool list = false;
  addFlags(app, inv, f);
  app.add_flag("--list", list, "List the sections and exit");
  try {
    app.parse(argc, argv);
    if (list) {
      for (const Section& s : kSections) std::cout << s.name << ": " << s.what << "\n";
      return 0;
    }
    applyLists(f, inv.options);
    applyFull(app, inv.options);
    inv.sections = chosenSections(f.sections);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) ? 2 : 0;
  }
  inv.command = "paprsek-bench";
  for (int i = 1; i < argc; ++i) inv.command += std::string(" ") + argv[i];
  return std::nullopt;
}

}  // namespace paprsek::bench
