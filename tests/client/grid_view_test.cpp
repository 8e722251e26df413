// The grid view against the rule's CPU implementation: hand-built grids of
// every fill and the shared reference vectors, reconstructed on the GPU
// (Mesa's software OpenGL under a virtual display) and read back.

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "app/window.h"
#include "client_harness.h"
#include "grid/grid_codec.h"
#include "grid/reconstruct.h"
#include "grid/texture_bitmap.h"
#include "grid_builder.h"
#include "render/texture/image_io.h"
#include "view/grid_cell_pass.h"
#include "view/grid_frame_view.h"
#include "view/screenshot.h"

namespace paprsek::test {
namespace {

using client::FrameCost;
using client::GridFrameView;
using client::ReceivedFrame;

ReceivedFrame frameOf(std::shared_ptr<const grid::GridFrame> g, int displayW, int displayH,
                      uint32_t number = 1) {
  ReceivedFrame f;
  f.mode = proto::StreamMode::Grid;
  f.info.number = number;
  f.info.width = uint16_t(displayW), f.info.height = uint16_t(displayH);
  f.grid = std::move(g);
  return f;
}

ReceivedFrame frameOf(const grid::GridFrame& g) {
  return frameOf(std::make_shared<grid::GridFrame>(g), g.width * g.scale, g.height * g.scale);
}

std::vector<uint8_t> reconstructed(const grid::GridFrame& g,
                                   const std::vector<grid::TextureBitmap>& bitmaps) {
  grid::BitmapTextures textures(bitmaps);
  std::vector<uint8_t> image;
  grid::reconstruct(g, &textures, image);
  return image;
}

/// The displayed frame from the traced image, as the server blows it up.
std::vector<uint8_t> upscaled(const std::vector<uint8_t>& traced, int tracedW, int scale, int w,
                              int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      std::copy_n(&traced[(size_t(y / scale) * size_t(tracedW) + size_t(x / scale)) * 3], 3,
                  &out[(size_t(y) * size_t(w) + size_t(x)) * 3]);
  return out;
}

std::vector<uint8_t> fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expectClose(const ImageDifference& d, const std::string& what) {
  std::cout << what << ": PSNR " << d.psnrDb << " dB, max difference " << d.maxChannelDifference
            << ", within 1: " << d.withinOne * 100 << "%, within 2: " << d.withinTwo * 100 << "%\n";
  EXPECT_GE(d.psnrDb, 40.0) << what;
  EXPECT_GE(d.withinTwo, 0.999) << what;
}

class GridView : public ::testing::Test {
 protected:
  /// A window of `w x h` with the view in its context.
  void open(int w, int h) {
    expectGlDriverInProcess();
    window_ = std::make_unique<client::Window>(w, h, false, false, "grid view test");
    view_ = std::make_unique<GridFrameView>();
  }
  void present(const ReceivedFrame& f) {
    FrameCost cost;
    view_->present(f, cost);
  }
  void setTextures(const std::vector<grid::TextureBitmap>& bitmaps, uint16_t scene = 0) {
    for (size_t i = 0; i < bitmaps.size(); ++i) view_->setTexture(scene, int32_t(i), bitmaps[i]);
  }
  /// The window's picture after the view drew into it.
  client::Pixels drawn() {
    const int w = window_->framebufferWidth(), h = window_->framebufferHeight();
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    view_->draw(w, h);
    return client::readFramebuffer(w, h);
  }

  VirtualDisplay display_;
  std::unique_ptr<client::Window> window_;
  std::unique_ptr<GridFrameView> view_;
};

TEST_F(GridView, EveryFillMatchesTheSoftwareReconstruction) {
  open(320, 240);
  const std::vector<grid::TextureBitmap> bitmaps = testBitmaps(3, 7);
  setTextures(bitmaps);
  struct Case {
    const char* name;
    GridRecipe recipe;
  } cases[] = {
      {"all fills", GridRecipe{.textures = 3}},
      {"interpolated", GridRecipe{.fillWeights = {1, 0, 0, 0}, .seed = 2}},
      {"textured", GridRecipe{.fillWeights = {0, 1, 0, 0}, .textures = 3, .seed = 3}},
      {"traced", GridRecipe{.fillWeights = {0, 0, 1, 0}, .seed = 4}},
      {"corner", GridRecipe{.fillWeights = {0, 0, 0, 1}, .seed = 5}},
      {"odd sizes, deep", GridRecipe{.width = 317,
                                     .height = 203,
                                     .baseWidth = 7,
                                     .baseHeight = 5,
                                     .depth = 6,
                                     .splitChance = 0.6,
                                     .textures = 3,
                                     .seed = 6}},
      {"cells below a pixel", GridRecipe{.width = 45,
                                         .height = 31,
                                         .baseWidth = 20,
                                         .baseHeight = 15,
                                         .depth = 2,
                                         .splitChance = 0.7,
                                         .textures = 3,
                                         .seed = 8}},
      // Cells more than twice as wide as tall along the image's edges.
      {"long cells at the edges", GridRecipe{.width = 320,
                                             .height = 24,
                                             .baseWidth = 4,
                                             .baseHeight = 1,
                                             .depth = 1,
                                             .splitChance = 0.5,
                                             .textures = 3,
                                             .seed = 9}},
  };
  for (const Case& c : cases) {
    const grid::GridFrame g = buildGrid(c.recipe);
    present(frameOf(g));
    client::Pixels gpu = view_->readTraced();
    ASSERT_EQ(gpu.width, g.width);
    ASSERT_EQ(gpu.height, g.height);
    ImageDifference d = compareImages(gpu.rgb, reconstructed(g, bitmaps));
    expectClose(d, c.name);
    RecordProperty(std::string("psnr_db ") + c.name, std::to_string(d.psnrDb));
  }
}

// A checker floor: cells inside one check drawn as interpolated cells under
// it, the others by the checker's shader, beside a bitmap's cells.
TEST_F(GridView, CheckerCellsMatchTheSoftwareReconstruction) {
  open(320, 240);
  std::vector<grid::TextureBitmap> textures = testBitmaps(2, 17);
  textures[0] = grid::checkerTexture({{0.9f, 0.85f, 0.8f}, {0.15f, 0.2f, 0.3f}, 1});
  setTextures(textures);
  GridRecipe recipe{.width = 320, .height = 240, .depth = 3, .textures = 2, .seed = 19};
  grid::GridFrame g = buildGrid(recipe);
  layOnAFloor(g, 60);
  present(frameOf(g));
  ImageDifference d = compareImages(view_->readTraced().rgb, reconstructed(g, textures));
  expectClose(d, "checker floor");
  EXPECT_LE(d.maxChannelDifference, 2);
}

// Each fill's cells are drawn kQuadsPerDraw quads at a time, and a cell of
// hundreds of pixels is one quad like any other.
TEST_F(GridView, LongRunsAndLargeCellsAreDrawnWhole) {
  open(64, 64);
  const std::vector<grid::TextureBitmap> bitmaps = testBitmaps(2, 11);
  setTextures(bitmaps);
  struct Case {
    const char* name;
    GridRecipe recipe;
  } cases[] = {
      {"runs of several draws", GridRecipe{.width = 640,
                                           .height = 480,
                                           .baseWidth = 40,
                                           .baseHeight = 30,
                                           .depth = 2,
                                           .splitChance = 0.5,
                                           .seed = 13}},
      {"cells of hundreds of pixels", GridRecipe{.width = 1200,
                                                 .height = 600,
                                                 .baseWidth = 2,
                                                 .baseHeight = 1,
                                                 .depth = 2,
                                                 .splitChance = 0.5,
                                                 .seed = 12}},
  };
  const grid::GridFrame grids[] = {buildGrid(cases[0].recipe), buildGrid(cases[1].recipe)};
  const auto interpolated =
      std::count_if(grids[0].cells.begin(), grids[0].cells.end(),
                    [](const grid::Cell& c) { return c.fill == grid::CellFill::Interpolate; });
  ASSERT_GT(interpolated, 2 * client::GridCellPass::kQuadsPerDraw) << "runs of one draw only";
  ASSERT_TRUE(std::any_of(grids[1].cells.begin(), grids[1].cells.end(), [](const grid::Cell& c) {
    return c.level <= 1 && c.fill != grid::CellFill::Traced;
  })) << "no drawn cell of 300 pixels or more";
  for (size_t i = 0; i < std::size(cases); ++i) {
    present(frameOf(grids[i]));
    ImageDifference d = compareImages(view_->readTraced().rgb, reconstructed(grids[i], bitmaps));
    expectClose(d, cases[i].name);
  }
}

// The views' frames cover their letterbox: only the bars around it are cleared.
TEST_F(GridView, ClearingAroundAFrameLeavesItsRectangle) {
  open(200, 100);
  auto redAt = [](const client::Pixels& p, int x) {
    const uint8_t* rgb = &p.rgb[(size_t(p.height / 2) * size_t(p.width) + size_t(x)) * 3];
    return rgb[0] == 255 && rgb[1] == 0;
  };
  glViewport(0, 0, 200, 100);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(1, 0, 0, 1);
  const client::ViewportRect shown = client::letterbox(100, 100, 200, 100);
  client::clearAround(shown, 200, 100);
  client::Pixels p = client::readFramebuffer(200, 100);
  EXPECT_TRUE(redAt(p, 10) && redAt(p, 49) && redAt(p, 150) && redAt(p, 190));
  EXPECT_FALSE(redAt(p, 50) || redAt(p, 100) || redAt(p, 149));
  client::clearAround({}, 200, 100);  // no frame: all of it
  EXPECT_TRUE(redAt(client::readFramebuffer(200, 100), 100));
}

TEST_F(GridView, TheWindowShowsTheFrameOneToOne) {
  open(317, 203);
  const std::vector<grid::TextureBitmap> bitmaps = testBitmaps(2, 9);
  setTextures(bitmaps);
  const grid::GridFrame g = buildGrid(
      GridRecipe{.width = 317, .height = 203, .baseWidth = 9, .baseHeight = 7, .seed = 10});
  present(frameOf(g));
  client::Pixels shown = drawn();
  expectClose(compareImages(shown.rgb, reconstructed(g, bitmaps)), "one to one");
}

TEST_F(GridView, AScaledGridIsBlownUpAndCroppedAsTheServerDoes) {
  // 321x241 shown at scale 2: a 161x121 traced image, its last column and
  // row half cut off.
  open(321, 241);
  const grid::GridFrame g = buildGrid(GridRecipe{.width = 161,
                                                 .height = 121,
                                                 .scale = 2,
                                                 .fillWeights = {1, 0, 1, 1},
                                                 .textures = 0,
                                                 .seed = 11});
  present(frameOf(std::make_shared<grid::GridFrame>(g), 321, 241));
  client::Pixels shown = drawn();
  expectClose(compareImages(shown.rgb, upscaled(reconstructed(g, {}), g.width, 2, 321, 241)),
              "scale 2");
}

TEST_F(GridView, GridLinesAreDrawCellOutlines) {
  open(320, 240);
  const grid::GridFrame g = buildGrid(GridRecipe{
      .width = 320, .height = 240, .fillWeights = {1, 0, 1, 1}, .textures = 0, .seed = 12});
  present(frameOf(g));
  view_->showGridLines(true);
  client::Pixels shown = drawn();
  std::vector<uint8_t> expected = reconstructed(g, {});
  grid::drawCellOutlines(g, expected.data(), g.width, g.height);
  expectClose(compareImages(shown.rgb, expected), "grid lines");
  view_->showGridLines(false);
  expectClose(compareImages(drawn().rgb, reconstructed(g, {})), "grid lines off");
}

TEST_F(GridView, BadFramesAreRejectedAndThePreviousOneStays) {
  open(160, 120);
  const grid::GridFrame g = buildGrid(GridRecipe{.fillWeights = {1, 0, 1, 1}, .textures = 0});
  present(frameOf(g));
  const client::Pixels before = view_->readTraced();
  FrameCost cost;
  // A size the grid cannot show.
  EXPECT_THROW(view_->present(frameOf(std::make_shared<grid::GridFrame>(g), 200, 120, 2), cost),
               client::FrameRejected);
  // A texture that has not arrived.
  grid::GridFrame textured = buildGrid(GridRecipe{.fillWeights = {0, 1, 0, 0}, .seed = 3});
  try {
    view_->present(frameOf(textured), cost);
    ADD_FAILURE() << "a frame with missing textures was taken";
  } catch (const client::FrameRejected& e) {
    EXPECT_NE(std::string(e.what()).find("has not arrived"), std::string::npos) << e.what();
  }
  // Bytes that are no grid, decoded by the view.
  ReceivedFrame garbage = frameOf(nullptr, 160, 120, 3);
  garbage.payload = {1, 2, 3, 4, 5};
  EXPECT_THROW(view_->present(garbage, cost), client::FrameRejected);
  EXPECT_EQ(view_->readTraced().rgb, before.rgb);
}

TEST_F(GridView, AFramesCodedBytesAreDecodedWhenNotDecodedYet) {
  open(160, 120);
  grid::GridFrame g =
      grid::decodeGrid(fileBytes(PAPRSEK_SOURCE_DIR "/tests/data/grid/mirrors/grid.bin"));
  ReceivedFrame f = frameOf(nullptr, g.width * g.scale, g.height * g.scale);
  f.payload = fileBytes(PAPRSEK_SOURCE_DIR "/tests/data/grid/mirrors/grid.bin");
  present(f);
  EXPECT_EQ(view_->readTraced().rgb, [&] {
    present(frameOf(g));
    return view_->readTraced().rgb;
  }());
}

class GridReferenceVector : public GridView, public ::testing::WithParamInterface<const char*> {};

TEST_P(GridReferenceVector, GivesItsExpectedImage) {
  const std::filesystem::path dir =
      std::filesystem::path(PAPRSEK_SOURCE_DIR) / "tests/data/grid" / GetParam();
  const grid::GridFrame g = grid::decodeGrid(fileBytes(dir / "grid.bin"));
  std::vector<grid::TextureBitmap> bitmaps;
  for (int id = 0; std::filesystem::exists(dir / ("texture-" + std::to_string(id) + ".bin")); ++id)
    bitmaps.push_back(
        grid::decodeTextureBitmap(fileBytes(dir / ("texture-" + std::to_string(id) + ".bin"))));
  open(g.width, g.height);
  setTextures(bitmaps);
  present(frameOf(g));
  const Image8 expected = readImage(dir / "expected.png");
  ASSERT_EQ(expected.width, g.width);
  ASSERT_EQ(expected.height, g.height);
  ImageDifference d = compareImages(view_->readTraced().rgb, expected.pixels);
  expectClose(d, GetParam());
  RecordProperty("psnr_db", std::to_string(d.psnrDb));
  EXPECT_EQ(compareImages(reconstructed(g, bitmaps), expected.pixels).maxChannelDifference, 0)
      << "the CPU rule itself gives expected.png";
}

INSTANTIATE_TEST_SUITE_P(Shared, GridReferenceVector, ::testing::Values("mirrors", "textured"));

}  // namespace
}  // namespace paprsek::test
