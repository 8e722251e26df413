// Grid mode end to end: grid frames arrive and reconstruct to the picture
// a JPEG frame of the same camera shows, the mode switches mid-session,
// grid settings show in the frames, textures travel once per scene, and
// refinements stay JPEG images.

#include <gtest/gtest.h>

#include "grid/grid_codec.h"
#include "harness.h"

namespace paprsek::test {
namespace {

using proto::FrameKind;
using proto::SettingKey;
using proto::StatKey;
using proto::StreamMode;

constexpr uint16_t kMirrors = 1, kTextured = 2;

proto::SettingEntry mode(StreamMode m) { return {SettingKey::StreamMode, int64_t(m)}; }

class GridStreamTest : public ::testing::Test {
 protected:
  /// Quiet 320x240 drafts of `scene`, subsampled on the default 80x60 grid.
  void start(uint16_t scene, StreamMode m) {
    auto s = quietSettings(320, 240);
    s.push_back({SettingKey::Subsample, true});
    s.push_back(mode(m));
    client.selectScene(scene);
    client.sendSettings(s);
    camera = client.sendCamera(sceneCamera(client, scene));
  }
  std::optional<ReceivedFrame> change(std::vector<proto::SettingEntry> entries) {
    return frameForSettings(client, client.sendSettings(std::move(entries)));
  }
  std::optional<ReceivedFrame> firstFrame() { return frameForCamera(client, camera); }
  /// A grid draft and a JPEG draft of the same camera and settings show
  /// the same picture within the JPEG's loss. At 640x480 and JPEG quality 95: at quality 85 the
  /// JPEG's own loss on the textured scene (about 35 dB against the exact image) leaves no margin
  /// for what is compared here, the two reconstructions.
  void expectSamePicture(uint16_t scene) {
    ASSERT_TRUE(change({{SettingKey::Width, int64_t(640)},
                        {SettingKey::Height, int64_t(480)},
                        {SettingKey::JpegQuality, int64_t(95)}}));
    auto grid = change({mode(StreamMode::Grid)});
    auto jpeg = change({mode(StreamMode::Jpeg)});
    ASSERT_TRUE(grid && jpeg);
    ASSERT_TRUE(grid->grid);
    ASSERT_FALSE(jpeg->grid);
    EXPECT_EQ(grid->info.sceneIndex, scene);
    EXPECT_EQ(grid->info.cameraSequence, jpeg->info.cameraSequence);
    EXPECT_GE(psnr(decode(*grid), decode(*jpeg)), 35.0) << client.welcome().scenes[scene].name;
  }

  ServerProcess server;
  ProbeClient client{clientOptions(server)};
  uint32_t camera = 0;
};

TEST_F(GridStreamTest, WelcomeOffersGrid) {
  EXPECT_EQ(client.welcome().capabilities & proto::kCapGrid, proto::kCapGrid);
}

TEST_F(GridStreamTest, GridFramesArriveAndReconstruct) {
  start(kMirrors, StreamMode::Grid);
  auto f = firstFrame();
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->grid);
  EXPECT_EQ(f->info.kind, FrameKind::Draft);
  EXPECT_EQ(statInt(*f, StatKey::StreamMode), 1);
  EXPECT_EQ(statInt(*f, StatKey::FrameBytes), int64_t(f->wireBytes));
  EXPECT_EQ(statInt(*f, StatKey::AssetBytes), 0);  // mirrors has no textures
  grid::GridFrame g = grid::decodeGrid(f->gridBytes);
  EXPECT_EQ(g.width, 320);
  EXPECT_EQ(g.baseWidth, 80);
  EXPECT_EQ(int64_t(g.cells.size()), statInt(*f, StatKey::GridCells));
  Image8 picture = decode(*f);
  EXPECT_EQ(picture.width, 320);
  EXPECT_EQ(picture.height, 240);
}

TEST_F(GridStreamTest, JpegAndGridOfTheSameCameraAgreeOnMirrors) {
  start(kMirrors, StreamMode::Jpeg);
  ASSERT_TRUE(firstFrame());
  expectSamePicture(kMirrors);
}

TEST_F(GridStreamTest, JpegAndGridOfTheSameCameraAgreeOnTextured) {
  start(kTextured, StreamMode::Jpeg);
  ASSERT_TRUE(firstFrame());
  expectSamePicture(kTextured);
}

TEST_F(GridStreamTest, ModeSwitchesMidSession) {
  start(kMirrors, StreamMode::Jpeg);
  auto jpeg = firstFrame();
  ASSERT_TRUE(jpeg);
  EXPECT_FALSE(jpeg->grid);
  EXPECT_EQ(statInt(*jpeg, StatKey::StreamMode), 0);
  auto grid = change({mode(StreamMode::Grid)});
  ASSERT_TRUE(grid);
  EXPECT_TRUE(grid->grid);
  uint32_t moved = client.sendCamera(shiftedCamera(client, kMirrors, 0.3f));
  auto gridMoved = frameForCamera(client, moved);
  ASSERT_TRUE(gridMoved);
  EXPECT_TRUE(gridMoved->grid);
  auto back = change({mode(StreamMode::Jpeg)});
  ASSERT_TRUE(back);
  EXPECT_FALSE(back->grid);
  EXPECT_EQ(decode(*back).width, 320);
}

TEST_F(GridStreamTest, GridModeSubsamplesEvenWithSubsampleOff) {
  start(kMirrors, StreamMode::Grid);
  ASSERT_TRUE(firstFrame());
  auto f = change({{SettingKey::Subsample, false}});
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->grid);
  EXPECT_LT(statInt(*f, StatKey::PrimaryRays), 320 * 240);
}

TEST_F(GridStreamTest, GridSizeChangeShowsInTheFrameAndThePicture) {
  start(kMirrors, StreamMode::Grid);
  ASSERT_TRUE(firstFrame());
  auto fine = change({{SettingKey::GridDepth, int64_t(0)}});
  auto coarse =
      change({{SettingKey::GridWidth, int64_t(20)}, {SettingKey::GridHeight, int64_t(15)}});
  ASSERT_TRUE(fine && coarse);
  EXPECT_EQ(statInt(*fine, StatKey::GridWidth), 80);
  EXPECT_EQ(statInt(*coarse, StatKey::GridWidth), 20);
  EXPECT_EQ(statInt(*coarse, StatKey::GridHeight), 15);
  EXPECT_EQ(statInt(*coarse, StatKey::GridDepth), 0);
  grid::GridFrame g = grid::decodeGrid(coarse->gridBytes);
  EXPECT_EQ(g.baseWidth, 20);
  EXPECT_EQ(g.baseHeight, 15);
  EXPECT_LT(statInt(*coarse, StatKey::GridSamples), statInt(*fine, StatKey::GridSamples));
  EXPECT_LT(psnr(decode(*fine), decode(*coarse)), 60.0);
}

TEST_F(GridStreamTest, TexturesAreSentOncePerSceneAndAgainAfterASwitch) {
  start(kTextured, StreamMode::Grid);
  auto first = firstFrame();
  ASSERT_TRUE(first);
  ASSERT_TRUE(first->grid);
  EXPECT_EQ(client.assets().deliveries(kTextured), 1);
  EXPECT_GT(statInt(*first, StatKey::AssetBytes), 0);
  ASSERT_TRUE(first->textures);
  EXPECT_EQ(first->textures->bitmaps().size(), 5u);  // bricks, tiles, checker, marble, wood

  auto moved = frameForCamera(client, client.sendCamera(shiftedCamera(client, kTextured, 0.2f)));
  ASSERT_TRUE(moved);
  EXPECT_EQ(statInt(*moved, StatKey::AssetBytes), 0);
  EXPECT_EQ(client.assets().deliveries(kTextured), 1);

  client.selectScene(kMirrors);
  ASSERT_TRUE(
      frameWhere(client, [](const ReceivedFrame& f) { return f.info.sceneIndex == kMirrors; }));
  client.selectScene(kTextured);
  auto again =
      frameWhere(client, [](const ReceivedFrame& f) { return f.info.sceneIndex == kTextured; });
  ASSERT_TRUE(again);
  EXPECT_EQ(client.assets().deliveries(kTextured), 2);
  EXPECT_GT(statInt(*again, StatKey::AssetBytes), 0);
  EXPECT_EQ(decode(*again).width, 320);
}

TEST_F(GridStreamTest, RefinementsStayJpegInGridMode) {
  start(kMirrors, StreamMode::Grid);
  ASSERT_TRUE(firstFrame());
  change({{SettingKey::Refinement, true}, {SettingKey::RefineDelayMs, int64_t(100)}});
  auto refined =
      frameWhere(client, [](const ReceivedFrame& f) { return f.info.kind == FrameKind::Refined; });
  ASSERT_TRUE(refined);
  EXPECT_FALSE(refined->grid);
  EXPECT_EQ(statInt(*refined, StatKey::StreamMode), 0);
  EXPECT_EQ(decode(*refined).width, 320);
}

TEST_F(GridStreamTest, BadGridSettingGetsAnErrorNamingIt) {
  start(kMirrors, StreamMode::Grid);
  ASSERT_TRUE(firstFrame());
  client.sendSettings({{SettingKey::GridWidth, int64_t(0)}});
  try {
    frameWhere(
        client, [](const ReceivedFrame&) { return false; }, Millis(3000));
  } catch (const probe::ServerError& e) {
    EXPECT_EQ(e.error.code, proto::ErrorCode::InvalidValue);
    EXPECT_EQ(e.error.text, "SetSettings: grid_width: expected 1..2048, got 0");
    return;
  }
  FAIL() << "grid_width 0 accepted";
}

TEST(GridStream, GridModeNeedsTheClientsGridCapability) {
  ServerProcess server;
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  c.send(proto::encode(proto::Hello{}));  // offers JPEG only
  auto welcome = c.receive(Millis(2000));
  ASSERT_TRUE(welcome && std::holds_alternative<proto::Welcome>(*welcome));
  c.send(proto::encode(proto::SetSettings{1, {mode(StreamMode::Grid)}}));
  auto e = errorThenClose(c);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, proto::ErrorCode::InvalidValue);
  EXPECT_EQ(e->text,
            "SetSettings: stream_mode grid: the client's Hello did not offer the grid capability");
}

}  // namespace
}  // namespace paprsek::test
