// Every protocol setting reaches the renderer's RenderSettings, and a new
// session starts from the renderer's own defaults.

#include "net/wire_convert.h"

#include <gtest/gtest.h>

namespace paprsek::net {
namespace {

RenderSettings converted(std::initializer_list<const char*> texts) {
  proto::SessionSettings s;
  for (const char* t : texts) proto::applySetting(s, proto::parseSettingText(t));
  Scene scene;
  scene.maxDepth = 3;
  return toRenderSettings(s, scene);
}

TEST(WireConvert, DefaultsAreTheRenderersOwn) {
  RenderSettings r = converted({});
  RenderSettings expected;
  expected.maxDepth = 3;  // the scene's
  EXPECT_EQ(r, expected);
  EXPECT_FALSE(r.validate());
}

TEST(WireConvert, FrameSettings) {
  RenderSettings r = converted({"width=320", "height=200", "max_depth=7", "samples_per_axis=3",
                                "shadows=false", "textures=false", "scale=4"});
  EXPECT_EQ(r.width, 320);
  EXPECT_EQ(r.height, 200);
  EXPECT_EQ(r.maxDepth, 7);
  EXPECT_EQ(r.samplesPerAxis, 3);
  EXPECT_FALSE(r.shadows);
  EXPECT_FALSE(r.textures);
  EXPECT_EQ(r.scale, 4);
}

TEST(WireConvert, Techniques) {
  RenderSettings r =
      converted({"tracer=reference", "accel=kdtree", "packet_width=8", "shadow_cache=true",
                 "shadow_volumes=false", "precompute=false", "eye_at_origin=false",
                 "screen_bounds=false", "light_buffers=false"});
  EXPECT_EQ(r.tracer, TracerKind::Reference);
  EXPECT_EQ(r.accel, AccelKind::KdTree);
  EXPECT_EQ(r.packetWidth, 8);
  EXPECT_TRUE(r.shadowCache);
  EXPECT_FALSE(r.shadowVolumes);
  EXPECT_FALSE(r.precompute);
  EXPECT_FALSE(r.eyeAtOrigin);
  EXPECT_FALSE(r.screenBounds);
  EXPECT_FALSE(r.lightBuffers);
  RenderSettings back = converted({"tracer=fast", "accel=bvh", "shadow_cache=false",
                                   "shadow_volumes=true", "precompute=true", "eye_at_origin=true",
                                   "screen_bounds=true", "light_buffers=true"});
  EXPECT_EQ(back.tracer, TracerKind::Fast);
  EXPECT_EQ(back.accel, AccelKind::Bvh);
  EXPECT_FALSE(back.shadowCache);
  EXPECT_TRUE(back.shadowVolumes);
  EXPECT_TRUE(back.precompute);
  EXPECT_TRUE(back.eyeAtOrigin);
  EXPECT_TRUE(back.screenBounds);
  EXPECT_TRUE(back.lightBuffers);
}

TEST(WireConvert, Subsampling) {
  RenderSettings r =
      converted({"subsample=true", "grid_width=40", "grid_height=30", "grid_depth=4", "fill=exact",
                 "edge=fill", "edge_corner_objects_only=true", "contrast=0.5"});
  const SubsampleSettings& s = r.subsample;
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.gridWidth, 40);
  EXPECT_EQ(s.gridHeight, 30);
  EXPECT_EQ(s.depth, 4);
  EXPECT_EQ(s.fill, UniformFill::Exact);
  EXPECT_EQ(s.edge, EdgeFill::Fill);
  EXPECT_TRUE(s.edgeCornerObjectsOnly);
  EXPECT_FLOAT_EQ(s.contrast, 0.5f);
  EXPECT_EQ(converted({"fill=interpolate", "edge=trace"}).subsample.fill, UniformFill::Interpolate);
  EXPECT_EQ(converted({"edge=trace"}).subsample.edge, EdgeFill::Trace);
  EXPECT_FALSE(s.gridOnly);  // a JPEG needs every pixel
}

TEST(WireConvert, GridModeAlwaysSubsamplesAndLeavesTheCellsToTheViewer) {
  const SubsampleSettings s = converted({"stream_mode=grid", "subsample=false"}).subsample;
  EXPECT_TRUE(s.enabled);
  EXPECT_TRUE(s.gridOnly);
}

TEST(WireConvert, EveryProtocolRangeIsOneTheRendererAccepts) {
  // The ends of each renderer setting's protocol range pass the renderer's
  // validation, so the protocol never lets through what the renderer refuses.
  for (const proto::SettingInfo& info : proto::settingTable()) {
    if (uint16_t(info.key) >= 0x0100 || info.type == proto::ValueType::Bool) continue;
    for (double bound : {info.min, info.max}) {
      proto::Value v =
          info.type == proto::ValueType::Int ? proto::Value(int64_t(bound)) : proto::Value(bound);
      proto::SessionSettings s;
      proto::applySetting(s, {info.key, v});
      Scene scene;
      auto error = toRenderSettings(s, scene).validate();
      EXPECT_FALSE(error) << info.name << "=" << proto::valueText(v) << ": " << *error;
    }
  }
}

}  // namespace
}  // namespace paprsek::net
