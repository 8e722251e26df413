// Section "mesh": the same rays (same mesh, camera and light) through our
// tracer and through Embree. Primary rays in 4x4 (16 lanes) or 4x2 (8
// lanes) pixel blocks, then shadow rays from the primary hit points to the
// light; every mode must agree with the baseline on hit or miss.

#include <filesystem>
#include <iostream>
#include <map>

#include "mesh_gen.h"
#include "paprsek_tracers.h"
#include "ray_bench.h"
#include "render/fast/fast_scene.h"
#include "scene_gen.h"
#include "sections/sections.h"
#include "timing.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include "embree_tracer.h"
#endif

namespace paprsek::bench {
namespace {

constexpr const char* kSection = "mesh";
constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";
const char* const kModeColumns[] = {"reference", "ours x1",   "ours x8",
                                    "ours x16",  "embree x1", "embree x16"};

struct MeshInput {
  std::string name;
  MeshData data;
};

std::vector<MeshInput> meshInputs(Context& ctx) {
  const BenchOptions& o = ctx.options();
  std::vector<MeshInput> inputs;
  std::string file = !o.meshFile.empty()               ? o.meshFile
                     : std::filesystem::exists(kBunny) ? kBunny
                                                       : "";
  if (!file.empty())
    inputs.push_back({std::filesystem::path(file).stem().string(), loadObj(file)});
  else
    ctx.report().note(kSection,
                      "no --mesh and no bunny: install glmark2-data (.ci/setup.sh --bench)");
  if (o.generatedTriangles > 0) inputs.push_back({"knot", rippledTorusKnot(o.generatedTriangles)});
  return inputs;
}

/// Everything traced for one mesh: every tracer's structure, each built up
/// to three times for the build-time medians.
struct MeshSetup {
  std::string name;
  size_t triangles = 0;
  Aabb bounds;
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<World> world;
  std::unique_ptr<FastScene> fast;
  std::vector<double> referenceBuildMs, fastBuildMs, embreeCommitMs;
#ifdef PAPRSEK_HAVE_EMBREE
  std::unique_ptr<EmbreeScene> embree;
#endif
};

Vec3 chosenLight(const BenchOptions& o, const Aabb& bounds) {
  return o.light ? *o.light : framingLight(bounds);
}

Camera chosenCamera(const BenchOptions& o, const Aabb& bounds) {
  if (!o.camera) return framingCamera(bounds, float(o.meshSize.width) / float(o.meshSize.height));
  const auto& v = *o.camera;
  return *Camera::lookAt({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9]);
}

MeshSetup buildSetup(Context& ctx, MeshInput input) {
  MeshSetup s;
  s.name = input.name;
  s.triangles = input.data.triangles.size();
  for (Vec3 p : input.data.positions) s.bounds.extend(p);
  int builds = std::min(ctx.options().reps, 3);
  std::shared_ptr<const Mesh> mesh;
  for (int i = 0; i < builds; ++i) {
    auto start = Clock::now();
    mesh = std::make_shared<const Mesh>(i + 1 < builds ? input.data : std::move(input.data), 0);
    s.referenceBuildMs.push_back(msSince(start));
  }
  s.scene = meshScene(mesh, chosenLight(ctx.options(), s.bounds), s.name);
  s.world = std::make_unique<World>(*s.scene, 0);
  for (int i = 0; i < builds; ++i) {
    s.fast = std::make_unique<FastScene>(*s.world, FastOptions{});
    s.fastBuildMs.push_back(s.fast->buildMs());
  }
#ifdef PAPRSEK_HAVE_EMBREE
  for (int i = 0; i < builds; ++i) {
    s.embree.reset();
    s.embree = std::make_unique<EmbreeScene>(mesh->data(), ctx.options().embreeQuality);
    s.embreeCommitMs.push_back(s.embree->commitMs());
  }
#endif
  return s;
}

TracerModes modesFor(const Context& ctx, const MeshSetup& s) {
  TracerModes modes;
  if (s.triangles <= ctx.options().referenceMaxTriangles) modes.push_back(makeReference(*s.world));
  modes.push_back(makeFastSingle(*s.fast));
  modes.push_back(makeFastPacket(*s.fast, 8));
  modes.push_back(makeFastPacket(*s.fast, 16));
#ifdef PAPRSEK_HAVE_EMBREE
  modes.push_back(makeEmbreeSingle(*s.embree));
  modes.push_back(makeEmbreePacket16(*s.embree));
#endif
  return modes;
}

/// The mode the others are checked against: Embree's single-ray API when
/// there is Embree, else our single-ray path.
std::unique_ptr<TracerMode> baselineMode(const MeshSetup& s) {
#ifdef PAPRSEK_HAVE_EMBREE
  return makeEmbreeSingle(*s.embree);
#else
  return makeFastSingle(*s.fast);
#endif
}

struct QueryResult {
  std::map<std::string, double> mrays;  // by mode name
  double minAgreement = 1;
};

QueryResult measureQuery(Context& ctx, const MeshSetup& s, const TracerModes& modes, Query q,
                         const Streams& streams, int threads, const TraceAnswers& baseline,
                         const std::string& baselineName) {
  auto runs = timeModes(ctx, modes, q, streams, threads, baseline);
  const char* kind = q == Query::Nearest ? "primary" : "shadow";
  checkAgreement(ctx, kSection,
                 s.name + " " + kind + " rays, " + std::to_string(threads) + " threads", runs,
                 baselineName);
  QueryResult result;
  for (const ModeRun& r : runs) {
    result.mrays[r.mode] = r.mrays;
    result.minAgreement = std::min(result.minAgreement, r.agreement);
    Json record = {
        {"type", "rays"}, {"mesh", s.name}, {"triangles", s.triangles}, {"baseline", baselineName}};
    record.update(runRecord(r, q, threads));
    ctx.report().add(kSection, record);
  }
  return result;
}

double bestOf(const std::map<std::string, double>& m, std::initializer_list<const char*> names) {
  double best = 0;
  for (const char* n : names)
    if (auto it = m.find(n); it != m.end()) best = std::max(best, it->second);
  return best;
}

double valueOf(const std::map<std::string, double>& m, const char* name) {
  return bestOf(m, {name});
}

void addRaysRow(Table& t, const MeshSetup& s, const char* kind, int threads, const QueryResult& r) {
  std::vector<std::string> row{s.name, kind, std::to_string(threads)};
  for (const char* mode : kModeColumns)
    row.push_back(r.mrays.count(mode) ? fixed(r.mrays.at(mode), 2) : "-");
  double oursPacket = bestOf(r.mrays, {"ours x8", "ours x16"});
  row.push_back(ratio(oursPacket, valueOf(r.mrays, "embree x16")));
  row.push_back(
      ratio(bestOf(r.mrays, {"ours x1", "ours x8", "ours x16"}), valueOf(r.mrays, "embree x1")));
  row.push_back(percent(r.minAgreement));
  t.addRow(row);
}

/// The targets at the largest thread count: primary >= 0.8x Embree's
/// packets and >= 1.5x its single-ray API, shadow >= 0.8x its packets.
void reportTargets(Context& ctx, Table& t, const MeshSetup& s, const QueryResult& primary,
                   const QueryResult& shadow) {
  struct Target {
    const char* what;
    double ours, embree, goal;
  } targets[] = {
      {"primary: ours packets / embree x16", bestOf(primary.mrays, {"ours x8", "ours x16"}),
       valueOf(primary.mrays, "embree x16"), 0.8},
      {"primary: ours best / embree x1", bestOf(primary.mrays, {"ours x1", "ours x8", "ours x16"}),
       valueOf(primary.mrays, "embree x1"), 1.5},
      {"shadow: ours packets / embree x16", bestOf(shadow.mrays, {"ours x8", "ours x16"}),
       valueOf(shadow.mrays, "embree x16"), 0.8},
  };
  for (const Target& g : targets) {
    if (g.embree <= 0) continue;
    double r = g.ours / g.embree;
    t.addRow({s.name, g.what, ratio(g.ours, g.embree), fixed(g.goal, 1) + "x",
              r >= g.goal ? "met" : "not met"});
    ctx.report().add(kSection, {{"type", "target"},
                                {"mesh", s.name},
                                {"what", g.what},
                                {"threads", ctx.maxThreads()},
                                {"ratio", r},
                                {"goal", g.goal}});
  }
}

void addBuildRow(Context& ctx, Table& t, const MeshSetup& s) {
  double mtri = double(s.triangles) / 1e6;
  double ours = median(s.fastBuildMs), ref = median(s.referenceBuildMs);
  double embree = s.embreeCommitMs.empty() ? 0 : median(s.embreeCommitMs);
  t.addRow({s.name, std::to_string(s.triangles), fixed(ours, 1), fixed(ours / mtri, 1),
            embree > 0 ? fixed(embree, 1) : "-", embree > 0 ? fixed(embree / mtri, 1) : "-",
            fixed(ref, 1), std::to_string(s.fast->primitiveCount())});
  ctx.report().add(kSection, {{"type", "build"},
                              {"mesh", s.name},
                              {"triangles", s.triangles},
                              {"ours_ms", ours},
                              {"ours_ms_per_mtri", ours / mtri},
                              {"embree_ms", embree},
                              {"embree_ms_per_mtri", embree / mtri},
                              {"reference_ms", ref},
                              {"builds", s.fastBuildMs.size()}});
}

void benchMesh(Context& ctx, MeshInput input, Table& rays, Table& builds, Table& targets) {
  const BenchOptions& o = ctx.options();
  std::cout << "mesh: " << input.name << ", " << input.data.triangles.size() << " triangles...\n";
  MeshSetup s = buildSetup(ctx, std::move(input));
  addBuildRow(ctx, builds, s);
  TracerModes modes = modesFor(ctx, s);
  Camera camera = chosenCamera(o, s.bounds);
  Streams primary = primaryStreams(camera, o.meshSize);
  auto baseline = baselineMode(s);
  ThreadPool& pool = ctx.pool(ctx.maxThreads());
  TraceAnswers primaryBase = answersOf(*baseline, Query::Nearest, primary, pool);
  std::map<int, QueryResult> primaryResults, shadowResults;
  for (int threads : o.threads) {
    primaryResults[threads] = measureQuery(ctx, s, modes, Query::Nearest, primary, threads,
                                           primaryBase, baseline->name());
    addRaysRow(rays, s, "primary", threads, primaryResults[threads]);
  }
  // Shadow rays start where the baseline's primary rays hit.
  float epsilon = 1e-4f * std::max(1.0f, length(s.bounds.extent()));
  Streams shadow = shadowStreams(primary, primaryBase.hitT, s.scene->lights[0].position, epsilon);
  TraceAnswers shadowBase = answersOf(*baseline, Query::Any, shadow, pool);
  for (int threads : o.threads) {
    shadowResults[threads] =
        measureQuery(ctx, s, modes, Query::Any, shadow, threads, shadowBase, baseline->name());
    addRaysRow(rays, s, "shadow", threads, shadowResults[threads]);
  }
  reportTargets(ctx, targets, s, primaryResults[ctx.maxThreads()], shadowResults[ctx.maxThreads()]);
}

}  // namespace

void runMeshSection(Context& ctx) {
  const BenchOptions& o = ctx.options();
  std::vector<std::string> columns{"mesh", "rays", "thr"};
  columns.insert(columns.end(), std::begin(kModeColumns), std::end(kModeColumns));
  columns.insert(columns.end(), {"ours pkt/E16", "ours best/E1", "min agree"});
  Table rays("mesh: Mrays/s, " + std::to_string(o.meshSize.width) + "x" +
                 std::to_string(o.meshSize.height) + ", median of " + std::to_string(o.reps),
             columns);
  Table builds("mesh: build time (median)",
               {"mesh", "triangles", "ours ms", "ours ms/Mtri", "embree ms", "embree ms/Mtri",
                "ref mesh BVH ms", "our prims"});
  Table targets("mesh: targets at " + std::to_string(ctx.maxThreads()) + " threads",
                {"mesh", "target", "ratio", "goal", ""});
#ifndef PAPRSEK_HAVE_EMBREE
  ctx.report().note(kSection, "built without Embree: install libembree-dev (.ci/setup.sh --bench)");
#endif
  for (MeshInput& input : meshInputs(ctx)) benchMesh(ctx, std::move(input), rays, builds, targets);
  builds.print(std::cout);
  rays.print(std::cout);
  if (!targets.empty()) targets.print(std::cout);
}

}  // namespace paprsek::bench
