// Image regression: small renders of every shipped scene against committed
// reference images. Tolerance: at most 0.5% of pixels may differ by more
// than 2/255 in a channel, and the mean absolute difference stays below
// 0.5/255 (compilers and CPU flags may move a silhouette pixel).
// PAPRSEK_UPDATE_REFERENCES=1 rewrites the references instead.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/core/renderer.h"
#include "render/scene/scene_loader.h"
#include "render/texture/image_io.h"

namespace paprsek {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = PAPRSEK_SOURCE_DIR;

struct ImageDiff {
  double fractionOver = 0;  // pixels with a channel off by more than 2
  double meanAbs = 0;       // mean absolute channel difference, in 1/255
};

ImageDiff compare(const Image8& a, const Image8& b) {
  size_t over = 0, sum = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 3) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      int d = std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]));
      worst = std::max(worst, d);
      sum += size_t(d);
    }
    over += worst > 2;
  }
  double pixels = double(a.pixels.size() / 3);
  return {double(over) / pixels, double(sum) / double(a.pixels.size())};
}

class SceneImage : public testing::TestWithParam<const char*> {};

TEST_P(SceneImage, MatchesReference) {
  std::string name = GetParam();
  auto scene = std::make_shared<const Scene>(loadScene(kSource / "scenes" / (name + ".json")));
  const CameraSpec& c = scene->camera;
  FrameRequest request{*Camera::lookAt(c.eye, c.target, c.up, c.fovY), {}, 0};
  request.settings.width = 160;
  request.settings.height = 120;
  request.settings.maxDepth = scene->maxDepth;
  FrameBuffers out;
  auto pool = makeThreadPool(0);
  Renderer(scene).render(request, out, *pool);

  fs::path reference = kSource / "tests/data/reference" / (name + ".png");
  if (std::getenv("PAPRSEK_UPDATE_REFERENCES")) {
    writePng(reference, out.image);
    GTEST_SKIP() << "wrote " << reference;
  }
  Image8 expected = readImage(reference);
  ASSERT_EQ(expected.width, out.image.width);
  ASSERT_EQ(expected.height, out.image.height);
  ImageDiff d = compare(out.image, expected);
  if (d.fractionOver > 0.005 || d.meanAbs > 0.5) {
    fs::path actual = fs::temp_directory_path() / ("paprsek-" + name + "-actual.png");
    writePng(actual, out.image);
    ADD_FAILURE() << name << ": " << d.fractionOver * 100 << "% of pixels off by more than 2, mean "
                  << d.meanAbs << "/255; this render: " << actual;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, SceneImage,
                         testing::Values("spheres", "mirrors", "textured", "csg", "glass", "mesh"),
                         [](const auto& param) { return std::string(param.param); });

}  // namespace
}  // namespace paprsek
