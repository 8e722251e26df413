// Grid frames and their textures recorded (--record) and replayed
// (--replay) with no server: the reference vectors, through the real
// paprsek-client, give their expected images.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "client_harness.h"
#include "grid/grid_codec.h"
#include "grid_builder.h"
#include "net/recording.h"
#include "protocol/codec.h"
#include "render/texture/image_io.h"

namespace paprsek::test {
namespace {

const std::filesystem::path kVectors =
    std::filesystem::path(PAPRSEK_SOURCE_DIR) / "tests/data/grid";

std::vector<uint8_t> fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Records the vector `name`: its textures as scene 0's assets, then its
/// grid as `frames` grid frames.
void recordVector(const std::string& name, const std::string& path, int frames) {
  const std::filesystem::path dir = kVectors / name;
  client::FrameRecorder recorder(path);
  int count = 0;
  while (std::filesystem::exists(dir / ("texture-" + std::to_string(count) + ".bin"))) ++count;
  for (int id = 0; id < count; ++id) {
    auto coded = std::make_shared<const std::vector<uint8_t>>(
        fileBytes(dir / ("texture-" + std::to_string(id) + ".bin")));
    recorder.write(client::event::TextureArrived{0, uint16_t(id), uint16_t(count), nullptr, coded});
  }
  const std::vector<uint8_t> bytes = fileBytes(dir / "grid.bin");
  const grid::GridFrame g = grid::decodeGrid(bytes);
  for (int n = 1; n <= frames; ++n) {
    client::ReceivedFrame f;
    f.info.number = uint32_t(n);
    f.info.width = uint16_t(g.width * g.scale), f.info.height = uint16_t(g.height * g.scale);
    f.mode = proto::StreamMode::Grid;
    f.payload = bytes;
    recorder.write(f);
  }
}

TEST(GridReplay, ARecordingKeepsTheFramesAndTheTextures) {
  ScratchDir dir("grid-recording");
  recordVector("textured", dir / "textured.rec", 2);
  client::Recording r = client::readRecording(dir / "textured.rec");
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].mode, proto::StreamMode::Grid);
  EXPECT_EQ(r.frames[0].payload, fileBytes(kVectors / "textured/grid.bin"));
  ASSERT_EQ(r.textures.size(), 3u);
  for (uint16_t id = 0; id < 3; ++id) {
    EXPECT_EQ(r.textures[id].textureId, id);
    EXPECT_EQ(r.textures[id].textureCount, 3);
    ASSERT_NE(r.textures[id].bitmap, nullptr);
    EXPECT_EQ(*r.textures[id].coded,
              fileBytes(kVectors / ("textured/texture-" + std::to_string(id) + ".bin")));
  }
}

TEST(GridReplay, AReplayedGridShowsItsExpectedImage) {
  VirtualDisplay display;
  ScratchDir dir("grid-replay");
  for (const char* name : {"mirrors", "textured"}) {
    const std::string rec = dir / "" + name + ".rec", shot = dir / "" + name + ".png";
    recordVector(name, rec, 3);
    ChildProcess replay(PAPRSEK_CLIENT_BIN,
                        {"--replay", rec, "--frames", "5", "--screenshot", shot});
    std::string out = replay.readAll(Millis(30000));
    ASSERT_EQ(replay.wait(Millis(5000)), 0) << out << replay.stderrText();
    EXPECT_NE(out.find("replayed 5 frames"), std::string::npos) << out;
    ImageDifference d =
        compareImages(readImage(shot).pixels, readImage(kVectors / name / "expected.png").pixels);
    std::cout << name << " replayed: PSNR " << d.psnrDb << " dB\n";
    EXPECT_GE(d.psnrDb, 40.0) << name;
  }
}

TEST(GridReplay, AnAssetCutShortIsRefusedNamingTheFile) {
  ScratchDir dir("grid-cut");
  {
    std::vector<uint8_t> asset = proto::encode(proto::SceneAsset{0, 0, 1, 10, 2});
    std::vector<uint8_t> chunk = proto::encodeSceneAssetChunk(0, 0, 0, std::vector<uint8_t>(5));
    std::ofstream(dir / "cut.rec", std::ios::binary)
        .write(reinterpret_cast<const char*>(asset.data()), std::streamsize(asset.size()))
        .write(reinterpret_cast<const char*>(chunk.data()), std::streamsize(chunk.size()));
  }
  try {
    client::readRecording(dir / "cut.rec");
    FAIL() << "a recording that ends inside an asset was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the file ends inside a scene asset"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace paprsek::test
