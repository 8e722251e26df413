// Adaptive subsampling (thesis 3.2.1) through the renderer's entry point:
// where cells split, what each fill mode produces, and that the grid it
// returns reconstructs to the very image it rendered.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "grid/canonical_order.h"
#include "grid/cell_geometry.h"
#include "grid/grid_codec.h"
#include "grid/reconstruct.h"
#include "render/core/renderer.h"
#include "render/geometry/primitives.h"
#include "render/geometry/transformed.h"
#include "render/scene/scene_loader.h"
#include "render/subsample/quality.h"
#include "render/subsample/texture_table.h"

namespace paprsek {
namespace {

constexpr int kW = 160, kH = 120;

Material matte(Color c, float reflectivity = 0) {
  Material m;
  m.color = c;
  m.reflectivity = reflectivity;
  return m;
}

/// A floor under the camera, seen from above, a ball on it, and lights.
std::shared_ptr<Scene> floorScene(std::vector<PointLight> lights, bool ball = true,
                                  float floorReflectivity = 0) {
  auto s = std::make_shared<Scene>();
  s->background = {0.2f, 0.3f, 0.5f};
  s->materials = {matte({0.8f, 0.8f, 0.8f}, floorReflectivity), matte({0.9f, 0.2f, 0.2f})};
  s->objects.push_back({"floor", std::make_shared<Plane>(Vec3{0, 0, 0}, Vec3{0, 1, 0}, 0), {}});
  if (ball) s->objects.push_back({"ball", std::make_shared<Sphere>(Vec3{0, 1, 0}, 1, 1), {}});
  s->lights = std::move(lights);
  return s;
}

FrameRequest request(bool subsample, int depth = 4) {
  FrameRequest r{*Camera::lookAt({0, 8, 0.01f}, {0, 0, 0}, {0, 1, 0}, 60), {}, 0};
  RenderSettings& s = r.settings;
  s.width = kW, s.height = kH, s.maxDepth = 2;
  s.subsample.enabled = subsample;
  s.subsample.gridWidth = 20, s.subsample.gridHeight = 15;
  s.subsample.depth = depth;
  s.subsample.contrast = 0;      // identifiers only, unless a test says otherwise
  s.subsample.edgeContrast = 0;  // the thesis's edge cells, traced or filled
  return r;
}

struct Rendered {
  FrameBuffers out;
  FrameStats stats;
};

Rendered render(std::shared_ptr<const Scene> scene, const FrameRequest& r) {
  static auto pool = makeThreadPool(2);
  Rendered result;
  result.stats = Renderer(std::move(scene)).render(r, result.out, *pool);
  return result;
}

const SubsampleStats& sub(const Rendered& r) { return *r.stats.subsample; }

TEST(Subsample, UniformRegionInterpolatesWithoutSplitting) {
  // The camera sees only the floor; the light is overhead, so every sample
  // sees the floor lit by it.
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}}, false);
  FrameRequest r = request(true);
  r.settings.subsample.contrast = 0.5f;
  Rendered g = render(scene, r);
  EXPECT_EQ(g.out.grid.cells.size(), 20u * 15u);
  EXPECT_EQ(sub(g).samples, 21u * 16u);
  EXPECT_EQ(sub(g).cellsByFill[size_t(grid::CellFill::Interpolate)], 20u * 15u);
  EXPECT_EQ(sub(g).pixelsInterpolated, size_t(kW * kH));
  EXPECT_EQ(sub(g).pixelsTraced, 0u);
  EXPECT_GT(psnr(g.out.image, render(scene, request(false)).out.image), 40);
}

TEST(Subsample, ObjectEdgeSplitsToTheDepthLimit) {
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}});
  // Base cells of 8 x 8 pixels, depth 3: filled from a corner, the edge
  // splits down to single pixels.
  FrameRequest filled = request(true, 3);
  filled.settings.subsample.edge = EdgeFill::Fill;
  Rendered corner = render(scene, filled);
  EXPECT_EQ(sub(corner).deepestLevel, 3);
  size_t pixelCells = 0;
  for (const grid::Cell& c : corner.out.grid.cells) pixelCells += c.level == 3;
  EXPECT_GT(pixelCells, 20u);  // the ball's outline is about 100 pixels long
  // Traced, it stops at cells of 2 x 2 pixels and traces their pixels.
  Rendered g = render(scene, request(true, 3));
  EXPECT_EQ(sub(g).deepestLevel, 2);
  EXPECT_GT(sub(g).edgeCells, 0u);
  size_t atLimit = 0;
  for (size_t i = 0; i < g.out.grid.cells.size(); ++i) {
    const grid::Cell& c = g.out.grid.cells[i];
    if (c.level != 2) continue;
    EXPECT_EQ(grid::cellBox(g.out.grid, c).pixelCount(), 4);
    atLimit += c.fill == grid::CellFill::Traced;
  }
  EXPECT_GT(atLimit, 20u);
  EXPECT_EQ(sub(g).pixelsTraced, 4 * sub(g).edgeCells);
  EXPECT_GT(g.out.grid.cells.size(), 20u * 15u);
  // Edge cells are traced, so the outline is as sharp as at full quality;
  // only the shading inside the ball is interpolated.
  const Image8 full = render(scene, request(false)).out.image;
  EXPECT_GT(psnr(g.out.image, full), 38);
  EXPECT_GT(fractionWithin(g.out.image, full, 8), 0.97);
}

size_t cellCount(std::shared_ptr<const Scene> scene, const FrameRequest& r) {
  return render(std::move(scene), r).out.grid.cells.size();
}

TEST(Subsample, ShadowEdgesOfTwoColouredLightsSplit) {
  // Two lights of different colours cast two shadows of the ball.
  auto scene = floorScene(
      {{"red", {-6, 8, 0}, {1, 0.2f, 0.2f}, 1, {}}, {"blue", {6, 8, 0}, {0.2f, 0.2f, 1}, 1, {}}});
  FrameRequest withShadows = request(true), noShadows = request(true);
  noShadows.settings.shadows = false;
  const size_t shadowed = cellCount(scene, withShadows), plain = cellCount(scene, noShadows);
  EXPECT_GT(shadowed, plain + 40) << "the two shadow outlines should split cells";
  // Both shadows keep their own colour: the interpolated image matches.
  EXPECT_GT(psnr(render(scene, withShadows).out.image, render(scene, request(false)).out.image),
            30);
}

TEST(Subsample, ShadowEdgeCellsTraceOnlyTheLightsTheirCornersDisagreeOn) {
  // A ball out of view shades the floor from one light; the other light
  // reaches the whole floor. Every edge cell is a shadow edge: its corners
  // saw the floor and the sun, and disagree on the lamp.
  auto scene = floorScene({{"sun", {0, 50, 0}, {0.6f, 0.6f, 0.6f}, 1, {}},
                           {"lamp", {14, 6, 0}, {1, 0.8f, 0.5f}, 1, {}}},
                          false);
  scene->objects.push_back({"ball", std::make_shared<Sphere>(Vec3{7, 3, 0}, 1.5f, 1), {}});
  const FrameRequest r = request(true, 1);
  Rendered g = render(scene, r);
  ASSERT_GT(sub(g).edgeCells, 10u);
  // Two shadow rays per sample, one per edge pixel (the lamp's).
  EXPECT_LE(g.stats.counters.shadowRays, 2 * sub(g).samples + sub(g).pixelsTraced);
  // Those pixels are still full quality's.
  const Image8 full = render(scene, request(false)).out.image;
  size_t traced = 0, equal = 0;
  for (const grid::Cell& c : g.out.grid.cells) {
    if (c.fill != grid::CellFill::Traced) continue;
    const grid::CellBox b = grid::cellBox(g.out.grid, c);
    for (int y = b.rows.begin; y < b.rows.end; ++y)
      for (int x = b.columns.begin; x < b.columns.end; ++x, ++traced)
        equal += std::memcmp(g.out.image.at(x, y), full.at(x, y), 3) == 0;
  }
  EXPECT_EQ(traced, sub(g).pixelsTraced);
  EXPECT_GE(double(equal), 0.999 * double(traced));
}

TEST(Subsample, ReflectionBoundarySplits) {
  auto mirror = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}}, true, 0.6f);
  auto matteFloor = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}}, true, 0);
  FrameRequest r = request(true);
  // The camera looks slantwise, so the floor mirrors the ball beside it.
  r.camera = *Camera::lookAt({0, 2, 7}, {0, 0.5f, 0}, {0, 1, 0}, 60);
  EXPECT_GT(cellCount(mirror, r), cellCount(matteFloor, r) + 20);
}

/// The spread of a cell's corners' texture coordinates, the wider of u's and v's.
float coordinateSpread(const grid::GridFrame& g, const grid::Cell& c) {
  float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
  for (uint32_t k : c.corners) {
    const grid::Sample& s = g.samples[k];
    lo[0] = std::min(lo[0], s.u), hi[0] = std::max(hi[0], s.u);
    lo[1] = std::min(lo[1], s.v), hi[1] = std::max(hi[1], s.v);
  }
  return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

TEST(Subsample, ARecedingTexturedPlaneIsInterpolatedPerspectiveCorrect) {
  // A checkered floor to the horizon: far away a cell spans many checks,
  // yet on a plane the perspective-correct rule gives each pixel its exact
  // coordinates, so such cells are interpolated and match full quality.
  // A checkered ball, turned so that its seam faces the camera, keeps the
  // seam rule.
  auto scene = floorScene({{"sun", {0, 50, 10}, {1, 1, 1}, 1, {}}});
  scene->objects[1].shape =
      transformShape(std::make_shared<Sphere>(Vec3{0, 0, 0}, 1, 1),
                     Transform::rotation({0, 1, 0}, -90).then(Transform::translation({0, 1, 0})));
  auto checks =
      std::make_shared<CheckerTexture>(Color{0.9f, 0.9f, 0.9f}, Color{0.1f, 0.2f, 0.1f}, 1);
  scene->materials[0].texture = scene->materials[1].texture = checks;
  FrameRequest r = request(true, 2);
  r.camera = *Camera::lookAt({0, 1.5f, 6}, {0, 0.5f, -20}, {0, 1, 0}, 60);
  r.settings.subsample.contrast = 0.1f;
  Renderer renderer(scene);
  auto pool = makeThreadPool(2);
  FrameBuffers out;
  const FrameStats stats = renderer.render(r, out, *pool);
  size_t wide = 0;
  for (const grid::Cell& c : out.grid.cells) {
    if (c.fill != grid::CellFill::Textured || coordinateSpread(out.grid, c) <= 0.5f) continue;
    ++wide;
    EXPECT_EQ(renderer.subsampler().sampleObject(c.corners[grid::kTopLeft]), 0);  // the floor
  }
  EXPECT_GT(wide, 20u);
  EXPECT_LT(stats.subsample->pixelsTraced, size_t(kW * kH) / 10);
  FrameRequest full = r;
  full.settings.subsample.enabled = false;
  FrameBuffers reference;
  renderer.render(full, reference, *pool);
  EXPECT_GT(psnr(out.image, reference.image), 30.0);
  // Without the depths, u and v blended as they are bend the checks.
  for (grid::Sample& s : out.grid.samples) s.depth = 1;
  TextureTable textures(*scene);
  Image8 bent(kW, kH);
  grid::reconstruct(out.grid, &textures, bent.pixels);
  EXPECT_LT(psnr(bent, reference.image), psnr(out.image, reference.image) - 3);
}

TEST(Subsample, ExactFillEqualsFullQualityWhereNothingFallsBetweenSamples) {
  auto scene = floorScene({{"key", {-3, 9, 2}, {1, 0.9f, 0.8f}, 1, {}},
                           {"fill", {4, 6, -2}, {0.3f, 0.4f, 0.9f}, 0.6f, {}}},
                          true, 0.3f);
  FrameRequest r = request(true, 4);
  r.settings.subsample.fill = UniformFill::Exact;
  r.settings.subsample.gridWidth = 40, r.settings.subsample.gridHeight = 30;
  Rendered exact = render(scene, r);
  EXPECT_EQ(sub(exact).pixelsTraced, size_t(kW * kH));
  EXPECT_GT(sub(exact).exactCells, 0u);
  EXPECT_GE(fractionWithin(exact.out.image, render(scene, request(false)).out.image, 1), 0.999);
}

TEST(Subsample, EdgeFillUsesNoTracingAtTheEdges) {
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}});
  FrameRequest r = request(true, 2);
  r.settings.subsample.edge = EdgeFill::Fill;
  Rendered g = render(scene, r);
  EXPECT_EQ(sub(g).pixelsTraced, 0u);
  EXPECT_GT(sub(g).cellsByFill[size_t(grid::CellFill::Corner)], 0u);
  r.settings.subsample.edge = EdgeFill::Trace;
  r.settings.subsample.edgeCornerObjectsOnly = true;
  Rendered corners = render(scene, r);
  EXPECT_GT(sub(corners).pixelsTraced, 0u);
  EXPECT_GT(psnr(corners.out.image, render(scene, request(false)).out.image), 35);
}

/// The largest channel difference between a cell's corner colours.
float cornerSpread(const grid::GridFrame& g, const grid::Cell& c) {
  float most = 0;
  for (uint32_t a : c.corners)
    for (uint32_t b : c.corners) {
      const grid::Rgb &p = g.samples[a].color, &q = g.samples[b].color;
      most = std::max({most, p.r - q.r, p.g - q.g, p.b - q.b});
    }
  return most;
}

TEST(Subsample, EdgeCellsWhoseColoursAgreeAreInterpolated) {
  // A faint lamp casts the ball's shadow beside it: its edge cells differ
  // in a light but hardly in colour, unlike the ball's outline on the floor.
  auto scene =
      floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}, {"lamp", {6, 4, 0}, {1, 1, 1}, 0.1f, {}}});
  FrameRequest thesis = request(true, 1);
  thesis.settings.subsample.contrast = 0.2f;  // no cell interpolated wider than that
  FrameRequest blended = thesis;
  blended.settings.subsample.edgeContrast = 0.2f;
  Rendered t = render(scene, thesis), g = render(scene, blended);
  EXPECT_EQ(sub(t).blendedCells, 0u);
  ASSERT_GT(sub(g).blendedCells, 10u);
  EXPECT_EQ(sub(g).edgeCells, sub(t).edgeCells);  // the same cells are mixed at the limit
  EXPECT_LT(sub(g).pixelsTraced, sub(t).pixelsTraced);
  size_t traced = 0;
  for (const grid::Cell& c : g.out.grid.cells) {
    if (c.fill == grid::CellFill::Traced) {
      ++traced;
      continue;
    }
    EXPECT_LE(cornerSpread(g.out.grid, c), 0.2f);
  }
  EXPECT_GT(traced, 10u);  // the ball's outline stays traced
  const Image8 full = render(scene, request(false)).out.image;
  EXPECT_GT(psnr(g.out.image, full), 35);
  // Exact fill keeps every edge traced: its pixels equal full quality's.
  blended.settings.subsample.fill = UniformFill::Exact;
  EXPECT_EQ(sub(render(scene, blended)).blendedCells, 0u);
}

TEST(Subsample, ContrastSplitsHighlightsInsideOneObject) {
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}});
  scene->materials[1].specular = 0.9f;
  scene->materials[1].shininess = 80;
  FrameRequest idsOnly = request(true), contrast = request(true);
  contrast.settings.subsample.contrast = 0.05f;
  EXPECT_GT(cellCount(scene, contrast), cellCount(scene, idsOnly));
}

/// A shipped scene from its own camera, subsampled with the default contrasts.
std::pair<std::shared_ptr<const Scene>, FrameRequest> shippedScene(const char* name) {
  auto scene =
      std::make_shared<const Scene>(loadScene(std::string(PAPRSEK_SOURCE_DIR) + "/scenes/" + name));
  FrameRequest r = request(true);
  const CameraSpec& c = scene->camera;
  r.camera = *Camera::lookAt(c.eye, c.target, c.up, c.fovY);
  r.settings.subsample.contrast = SubsampleSettings{}.contrast;
  r.settings.subsample.edgeContrast = SubsampleSettings{}.edgeContrast;
  return {scene, r};
}

TEST(Subsample, GridReconstructsToTheRenderedImage) {
  for (const char* name : {"textured.json", "mirrors.json"}) {
    auto [scene, r] = shippedScene(name);
    Rendered g = render(scene, r);
    TextureTable textures(*scene);
    std::vector<uint8_t> rebuilt;
    grid::reconstruct(g.out.grid, &textures, rebuilt);
    EXPECT_EQ(rebuilt, g.out.image.pixels) << name;
    if (std::string(name) == "textured.json") {
      EXPECT_GT(sub(g).cellsByFill[size_t(grid::CellFill::Textured)], 0u);
    }
  }
}

// Grid streaming: the viewer draws the cells, so the server fills only the
// traced ones' pixels and the grid it sends is the same.
TEST(Subsample, GridOnlyFramesMakeTheSameGridAndFillOnlyTheTracedCells) {
  static auto pool = makeThreadPool(2);
  for (const char* name : {"textured.json", "mirrors.json"}) {
    auto [scene, r] = shippedScene(name);
    Rendered filled = render(scene, r);
    r.settings.subsample.gridOnly = true;
    constexpr uint8_t kUntouched = 7;
    FrameBuffers gridOnly;
    gridOnly.image.resize(kW, kH);
    std::fill(gridOnly.image.pixels.begin(), gridOnly.image.pixels.end(), kUntouched);
    Renderer(scene).render(r, gridOnly, *pool);
    EXPECT_EQ(gridOnly.grid, filled.out.grid) << name;
    size_t written = 0;
    for (size_t i = 0; i < gridOnly.image.pixels.size(); i += 3) {
      const bool untouched = std::all_of(&gridOnly.image.pixels[i], &gridOnly.image.pixels[i] + 3,
                                         [](uint8_t b) { return b == kUntouched; });
      if (untouched) continue;
      ++written;
      EXPECT_TRUE(std::equal(&gridOnly.image.pixels[i], &gridOnly.image.pixels[i] + 3,
                             &filled.out.image.pixels[i]))
          << name << ": pixel " << i / 3;
    }
    EXPECT_EQ(written, filled.out.grid.tracedPixels.size() / 3) << name;
    EXPECT_LT(written, gridOnly.image.pixels.size() / 3 / 2) << name;
  }
}

TEST(Subsample, GridSurvivesItsWireFormAndComesOutSmall) {
  const std::string dir = std::string(PAPRSEK_SOURCE_DIR) + "/scenes/";
  auto scene = std::make_shared<const Scene>(loadScene(dir + "textured.json"));
  FrameRequest r = request(true);
  const CameraSpec& c = scene->camera;
  r.camera = *Camera::lookAt(c.eye, c.target, c.up, c.fovY);
  r.settings.width = 640, r.settings.height = 480;
  r.settings.subsample.gridWidth = 80, r.settings.subsample.gridHeight = 60;
  r.settings.subsample.contrast = 0.1f;
  Rendered g = render(scene, r);
  ASSERT_TRUE(grid::hasCanonicalOrder(g.out.grid));
  const std::vector<uint8_t> wire = grid::encodeGrid(g.out.grid);
  EXPECT_EQ(grid::decodeGrid(wire), g.out.grid);
  EXPECT_LT(wire.size(), g.out.image.pixels.size() * 2 / 3);  // smaller than the raw pixels
}

TEST(Subsample, ReferenceAndFastTracersMakeTheSameGrid) {
  auto scene = floorScene({{"key", {-3, 9, 2}, {1, 1, 1}, 1, {}}}, true, 0.3f);
  FrameRequest fast = request(true), reference = request(true);
  reference.settings.tracer = TracerKind::Reference;
  Rendered a = render(scene, fast), b = render(scene, reference);
  EXPECT_EQ(a.out.grid.cells.size(), b.out.grid.cells.size());
  EXPECT_GE(fractionWithin(a.out.image, b.out.image, 1), 0.999);
}

TEST(Subsample, ExactFillOfBothTracersAgrees) {
  // The fast tracer fills exact cells in packets pinned to the corners'
  // path, the reference one pixel by pixel (PinnedPolicy).
  auto scene = floorScene({{"key", {-3, 9, 2}, {1, 0.9f, 0.8f}, 1, {}},
                           {"fill", {4, 6, -2}, {0.3f, 0.4f, 0.9f}, 0.6f, {}}},
                          true, 0.3f);
  FrameRequest fast = request(true), reference = request(true);
  fast.settings.subsample.fill = reference.settings.subsample.fill = UniformFill::Exact;
  reference.settings.tracer = TracerKind::Reference;
  Rendered a = render(scene, fast), b = render(scene, reference);
  EXPECT_EQ(a.out.grid.cells.size(), b.out.grid.cells.size());
  EXPECT_GT(sub(a).exactCells, 0u);
  EXPECT_GE(fractionWithin(a.out.image, b.out.image, 1), 0.999);
  EXPECT_GE(fractionWithin(a.out.image, render(scene, request(false)).out.image, 1), 0.999);
}

TEST(Subsample, ScaleTracesFewerPixelsAndBlowsThemUp) {
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}});
  FrameRequest r = request(false);
  r.settings.scale = 4;
  Rendered g = render(scene, r);
  EXPECT_EQ(g.out.image.width, kW);
  EXPECT_EQ(g.out.traced.width, kW / 4);
  EXPECT_EQ(g.stats.counters.primaryRays, size_t(kW / 4 * kH / 4));
  EXPECT_EQ(0, std::memcmp(g.out.image.at(0, 0), g.out.image.at(3, 3), 3));
}

TEST(Subsample, GridOnlyFramesOfAPixelSizeAreNotBlownUp) {
  auto scene = floorScene({{"sun", {0, 50, 0}, {1, 1, 1}, 1, {}}});
  FrameRequest r = request(true);
  r.settings.scale = 2;
  Rendered filled = render(scene, r);
  r.settings.subsample.gridOnly = true;
  Rendered gridOnly = render(scene, r);
  EXPECT_EQ(gridOnly.out.grid, filled.out.grid);
  EXPECT_EQ(filled.out.image.width, kW);
  EXPECT_TRUE(gridOnly.out.image.pixels.empty());  // the frame's image is the viewer's to make
}

}  // namespace
}  // namespace paprsek
