// The real paprsek-client against grid mode input a real server never
// sends: grids that do not decode, textures that never came, assets out
// of sequence. Each is reported by name; the client never stops.

#include <gtest/gtest.h>
#include <signal.h>

#include "client_harness.h"
#include "fake_server.h"
#include "protocol/codec.h"

namespace paprsek::test {
namespace {

proto::GridFrame gridFrame(uint32_t number, std::vector<uint8_t> bytes) {
  proto::GridFrame f;
  f.info = flatFrame(number, 64, 48, 0).info;
  f.grid = std::move(bytes);
  return f;
}

TEST(GridFaults, BadGridInputIsReportedAndTheClientGoesOn) {
  VirtualDisplay display;
  FakeServer server;
  ClientProcess client({"--port", std::to_string(server.port()), "--size", "64x48"});
  auto first = server.accept(Millis(20000));
  ASSERT_TRUE(first && first->handshake(Millis(20000))) << client.log();
  // A grid that does not decode: rejected, the connection kept.
  first->send(proto::encode(gridFrame(1, std::vector<uint8_t>(300, 0x5a))));
  ASSERT_NE(client.waitFor("error frame rejected: frame 1: grid:"), "") << client.log();
  // A chunk with no asset before it: the stream is out of step, so the
  // client drops the connection and dials again.
  first->send(proto::encode(proto::SceneAssetChunk{0, 0, 0, {1, 2, 3}}));
  ASSERT_NE(client.waitFor("error bad message from the server: SceneAssetChunk: no SceneAsset"), "")
      << client.log();
  auto second = server.accept(Millis(10000));
  ASSERT_TRUE(second && second->handshake(Millis(10000))) << client.log();
  // An asset whose bytes are no texture: named, and the stream goes on.
  second->send(proto::encode(proto::SceneAsset{0, 0, 1, 4, 1}));
  second->send(proto::encode(proto::SceneAssetChunk{0, 0, 0, {1, 2, 3, 4}}));
  ASSERT_NE(client.waitFor("error bad scene asset: texture 0 of scene 0:"), "") << client.log();
  second->send(proto::encode(flatFrame(1, 64, 48, 90)));
  ASSERT_NE(client.waitFor("frame number=1 mode=jpeg"), "") << client.log();
  client.process().signal(SIGTERM);
  EXPECT_EQ(client.finish(), 0) << client.log();
}

}  // namespace
}  // namespace paprsek::test
