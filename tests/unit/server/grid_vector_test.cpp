// The shared reference grid vectors (tests/data/grid/): their files agree
// with each other, and the renderer still makes what they hold. The probe's
// and the client's tests check the same vectors from their side.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grid/grid_codec.h"
#include "grid/reconstruct.h"
#include "render/core/renderer.h"
#include "render/scene/scene_loader.h"
#include "render/subsample/grid_export.h"
#include "render/subsample/quality.h"
#include "render/subsample/texture_bake.h"
#include "render/texture/image_io.h"

namespace paprsek {
namespace {

const std::filesystem::path kVectors =
    std::filesystem::path(PAPRSEK_SOURCE_DIR) / "tests/data/grid";

struct Vector {
  const char* name;
  std::filesystem::path scene;
};

// The settings tests/data/grid/README.md generates the vectors with.
constexpr int kBakeSide = 64;
RenderSettings vectorSettings() {
  RenderSettings s;
  s.width = 160, s.height = 120;
  s.subsample.enabled = true;
  s.subsample.gridWidth = 20, s.subsample.gridHeight = 15;
  s.subsample.depth = 3;
  s.subsample.contrast = 0.1f;
  return s;
}

class GridVector : public testing::TestWithParam<Vector> {
 protected:
  std::filesystem::path dir() const { return kVectors / GetParam().name; }
};

TEST_P(GridVector, ReconstructsToItsExpectedImage) {
  const GridFiles files = loadGridFiles(dir());
  const grid::BitmapTextures textures(files.textures);
  std::vector<uint8_t> image;
  grid::reconstruct(files.grid, &textures, image);
  const Image8 expected = readImage(dir() / "expected.png");
  ASSERT_EQ(expected.width, files.grid.width);
  ASSERT_EQ(expected.height, files.grid.height);
  EXPECT_EQ(image, expected.pixels);
}

TEST_P(GridVector, SurvivesReencoding) {
  const GridFiles files = loadGridFiles(dir());
  EXPECT_EQ(grid::decodeGrid(grid::encodeGrid(files.grid)), files.grid);
  for (const grid::TextureBitmap& t : files.textures)
    EXPECT_EQ(grid::decodeTextureBitmap(grid::encodeTextureBitmap(t)), t);
}

TEST_P(GridVector, RendererStillMakesIt) {
  auto scene = std::make_shared<const Scene>(loadScene(GetParam().scene));
  const CameraSpec& c = scene->camera;
  const FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), vectorSettings(), 0};
  auto pool = makeThreadPool(2);
  FrameBuffers out;
  Renderer(scene).render(request, out, *pool);
  // Receivers' view of this render: its grid with the baked textures.
  const grid::BitmapTextures textures(sceneTextureBitmaps(*scene, kBakeSide));
  Image8 image(out.grid.width, out.grid.height);
  grid::reconstruct(out.grid, &textures, image.pixels);
  // Not byte for byte: compilers may round the tracer's arithmetic
  // differently, and a sample on an edge may then split another way.
  EXPECT_GE(psnr(image, readImage(dir() / "expected.png")), 40.0);
}

INSTANTIATE_TEST_SUITE_P(Vectors, GridVector,
                         testing::Values(Vector{"mirrors",
                                                std::filesystem::path(PAPRSEK_SOURCE_DIR) /
                                                    "scenes/mirrors.json"},
                                         Vector{"textured", kVectors / "textured.json"}),
                         [](const auto& param) { return std::string(param.param.name); });

TEST(GridVectorFiles, NameTheFileThatIsWrong) {
  const auto dir = std::filesystem::temp_directory_path() / "paprsek_grid_vector_test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kVectors / "textured/grid.bin", dir / "grid.bin",
                             std::filesystem::copy_options::overwrite_existing);
  { std::ofstream(dir / "texture-0.bin") << "not zstd"; }
  try {
    loadGridFiles(dir);
    FAIL() << "a bad texture file loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("texture-0.bin"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace paprsek
