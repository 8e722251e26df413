// Screen-space bounds (thesis 3.1.4): which render tiles list which objects.

#include "render/fast/screen_tiles.h"

#include <gtest/gtest.h>

#include <set>

#include "render/core/tile.h"
#include "render/fast/fast_scene.h"
#include "render/fast/fast_scene_impl.h"
#include "render/fast/primary_frame.h"

namespace paprsek {
namespace {

// Eye at the origin looking down -z with a 90 degree field of view: on a
// 64 x 64 image, x / -z = sx and y / -z = sy span -1..1, in 4 x 4 tiles.
constexpr int kSide = 64, kTile = 16;

Camera testCamera() { return *Camera::lookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90); }

/// A small cube of half-size h whose centre at depth z projects to pixel (px, py).
Aabb cubeAt(float px, float py, float z, float h = 0.1f) {
  const Vec3 c{(2 * px / kSide - 1) * z, (1 - 2 * py / kSide) * z, -z};
  return {c - Vec3{h}, c + Vec3{h}};
}

/// The tiles whose lists hold `id`.
std::set<size_t> tilesListing(const ScreenTiles& tiles, int32_t id) {
  std::set<size_t> found;
  for (size_t t = 0; t < tiles.tileCount(); ++t)
    for (const ScreenItem& item : tiles.tile(t))
      if (item.id == id) found.insert(t);
  return found;
}

ScreenTiles begun() {
  ScreenTiles tiles;
  tiles.begin(testCamera(), kSide, kSide, kTile);
  return tiles;
}

TEST(ScreenTiles, AnObjectInsideOneTileIsListedThereOnly) {
  ScreenTiles tiles = begun();
  tiles.addBox(cubeAt(40, 24, 10), 7);  // tile column 2, row 1
  tiles.finish();
  EXPECT_EQ(tilesListing(tiles, 7), std::set<size_t>{tiles.tileAt(32, 16)});
  EXPECT_EQ(tiles.tileAt(32, 16), 6u);
}

TEST(ScreenTiles, ObjectsOffScreenOrBehindTheEyeAreInNoList) {
  ScreenTiles tiles = begun();
  tiles.addBox(cubeAt(200, 24, 10), 1);               // right of the image
  tiles.addBox(cubeAt(24, -90, 10), 2);               // above it
  tiles.addBox({Vec3{-1, -1, 5}, Vec3{1, 1, 6}}, 3);  // behind the eye
  tiles.finish();
  for (int32_t id : {1, 2, 3}) EXPECT_TRUE(tilesListing(tiles, id).empty()) << id;
  for (size_t t = 0; t < tiles.tileCount(); ++t) EXPECT_TRUE(tiles.tile(t).empty());
}

TEST(ScreenTiles, AnObjectAcrossTheEyesPlaneIsEverywhere) {
  ScreenTiles tiles = begun();
  tiles.addBox({Vec3{2, -1, -1}, Vec3{3, 1, 1}}, 4);  // beside the eye, reaching in front
  tiles.addEverywhere(5);
  tiles.finish();
  EXPECT_EQ(tilesListing(tiles, 4).size(), tiles.tileCount());
  EXPECT_EQ(tilesListing(tiles, 5).size(), tiles.tileCount());
}

TEST(ScreenTiles, AnObjectOverTileBordersIsInEachTileItCovers) {
  ScreenTiles tiles = begun();
  tiles.addBox(cubeAt(32, 32, 10, 0.5f), 8);  // the image centre: four tiles meet there
  tiles.finish();
  EXPECT_EQ(tilesListing(tiles, 8), (std::set<size_t>{5, 6, 9, 10}));
}

TEST(ScreenTiles, ListsAreNearestFirst) {
  ScreenTiles tiles = begun();
  tiles.addBox(cubeAt(40, 24, 20), 1);
  tiles.addBox(cubeAt(40, 24, 5), 2);
  tiles.addBox(cubeAt(40, 24, 10), 3);
  tiles.finish();
  std::vector<int32_t> order;
  for (const ScreenItem& item : tiles.tile(6)) order.push_back(item.id);
  EXPECT_EQ(order, (std::vector<int32_t>{2, 3, 1}));
  // The eye's distance to the nearest cube's closest corner, (1.15, 1.15, -4.9).
  EXPECT_NEAR(tiles.tile(6)[0].near, 5.163f, 1e-3f);
}

TEST(ScreenTiles, AFloorIsListedBelowItsHorizonOnly) {
  ScreenTiles tiles = begun();
  tiles.addPlane({0, -1, 0}, {0, 1, 0}, 9);  // under the eye: seen below the image's middle
  tiles.addBox(cubeAt(8, 56, 10), 1);
  tiles.finish();
  const std::set<size_t> floor = tilesListing(tiles, 9);
  for (size_t t = 0; t < tiles.tileCount(); ++t) EXPECT_EQ(floor.count(t), t >= 4u) << t;
  // Planes come ahead of the boxes.
  EXPECT_EQ(tiles.tile(tiles.tileAt(0, 48))[0].id, 9);
}

TEST(ScreenTiles, TheSameFrameAgainReusesItsMemory) {
  ScreenTiles tiles = begun();
  tiles.addBox(cubeAt(32, 32, 10, 0.5f), 8);
  tiles.finish();
  const ScreenItem* first = tiles.tile(5).data();
  tiles.begin(testCamera(), kSide, kSide, kTile);
  tiles.addBox(cubeAt(32, 32, 10, 0.5f), 8);
  tiles.finish();
  EXPECT_EQ(tiles.tile(5).data(), first);
}

/// A sphere in front of the camera, one far off to the side and a floor.
Scene threeObjects() {
  Scene s;
  s.materials.resize(1);
  s.objects.push_back({"seen", std::make_shared<Sphere>(Vec3{0, 0, -10}, 1, 0), {}});
  s.objects.push_back({"aside", std::make_shared<Sphere>(Vec3{40, 0, -10}, 1, 0), {}});
  s.objects.push_back({"floor", std::make_shared<Plane>(Vec3{0, -1, 0}, Vec3{0, 1, 0}, 0), {}});
  return s;
}

TEST(ScreenTiles, FastSceneListsOnlyWhatTheCameraCanSee) {
  const Scene scene = threeObjects();
  const World world(scene, 0);
  const FastScene fast(world, {});
  RenderSettings settings;
  settings.width = settings.height = kSide;
  settings.screenBounds = true;
  PrimaryFrame frame;
  fast.preparePrimary(testCamera(), settings, frame);
  ASSERT_TRUE(frame.screenBounds && frame.listed[0]);
  std::set<uint32_t> objects;
  for (size_t t = 0; t < frame.tiles.tileCount(); ++t)
    for (const ScreenItem& item : frame.tiles.tile(t)) objects.insert(fast.objectOf(item.id));
  EXPECT_EQ(objects, (std::set<uint32_t>{0, 2}));
  // The centre sphere (radius 1 at distance 10, about 3 pixels) lies in the four middle tiles.
  std::set<size_t> seen;
  for (size_t t = 0; t < frame.tiles.tileCount(); ++t)
    for (const ScreenItem& item : frame.tiles.tile(t))
      if (fast.objectOf(item.id) == 0) seen.insert(t);
  EXPECT_EQ(seen, (std::set<size_t>{5, 6, 9, 10}));
}

}  // namespace
}  // namespace paprsek
