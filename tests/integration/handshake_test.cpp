// Handshake, versions, tokens, client limits, ping.

#include <gtest/gtest.h>

#include "harness.h"

namespace paprsek::test {
namespace {

using proto::ErrorCode;

TEST(Handshake, WelcomeListsScenesInThesisOrderAndStartsOnMirrors) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  const proto::Welcome& w = client.welcome();
  EXPECT_EQ(w.version, proto::kProtocolVersion);
  EXPECT_EQ(w.framesInFlight, proto::kFramesInFlight);
  EXPECT_EQ(w.capabilities & proto::kCapJpeg, proto::kCapJpeg);
  ASSERT_GE(w.scenes.size(), 6u);
  EXPECT_EQ(w.scenes[0].name, "spheres");
  EXPECT_EQ(w.scenes[1].name, "mirrors");
  EXPECT_EQ(w.scenes[2].name, "textured");
  EXPECT_EQ(w.currentScene, 1);
  EXPECT_TRUE(w.scenes[1].animated);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Handshake, StartSceneByName) {
  ServerProcess server({"--scene", "glass"});
  ProbeClient client(clientOptions(server));
  EXPECT_EQ(client.welcome().scenes[client.welcome().currentScene].name, "glass");
}

TEST(Handshake, NoFramesUntilTheFirstCamera) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.sendSettings(quietSettings());
  EXPECT_FALSE(client.nextFrame(Millis(300)));
  uint32_t seq = client.sendCamera(sceneCamera(client, 1));
  auto f = client.nextFrame(Millis(5000));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->info.cameraSequence, seq);
  EXPECT_EQ(f->info.kind, proto::FrameKind::Draft);
}

TEST(Handshake, VersionMismatchIsAnErrorThenClose) {
  ServerProcess server;
  try {
    ProbeClient client(clientOptions(server), 2);
    FAIL() << "accepted protocol version 2";
  } catch (const probe::ServerError& e) {
    EXPECT_EQ(e.error.code, ErrorCode::VersionMismatch);
    EXPECT_EQ(e.error.messageType, uint16_t(proto::MessageType::Hello));
    EXPECT_EQ(e.error.text,
              "Hello: protocol version 2 not supported; this server speaks version 1");
  }
}

TEST(Handshake, AnythingBeforeHelloIsAnError) {
  ServerProcess server;
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  c.send(proto::encode(proto::Ping{1}));
  auto e = errorThenClose(c);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::UnexpectedMessage);
  EXPECT_EQ(e->text, "Ping: expected Hello first");
}

TEST(Handshake, SilentClientTimesOut) {
  ServerProcess server({"--handshake-timeout", "300"});
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  auto e = errorThenClose(c, Millis(3000));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::Timeout);
}

TEST(Handshake, TokenRequiredRefusedAndAccepted) {
  ServerProcess server({"--token", "s3cret"});
  auto o = clientOptions(server);
  EXPECT_THROW(ProbeClient{o}, probe::TokenRequired);

  o.token = "wrong";
  try {
    ProbeClient client(o);
    FAIL() << "wrong token accepted";
  } catch (const probe::ServerError& e) {
    EXPECT_EQ(e.error.code, ErrorCode::AuthFailed);
    EXPECT_EQ(e.error.text, "AuthResponse: wrong token");
  }

  o.token = "s3cret";
  ProbeClient client(o);
  client.sendSettings(quietSettings());
  client.sendCamera(sceneCamera(client, 1));
  EXPECT_TRUE(client.nextFrame(Millis(5000)));
}

TEST(Handshake, CameraInsteadOfAuthResponseIsRefused) {
  ServerProcess server({"--token", "s3cret"});
  probe::Connection c("127.0.0.1", server.port(), Millis(2000));
  c.send(proto::encode(proto::Hello{}));
  auto challenge = c.receive(Millis(2000));
  ASSERT_TRUE(challenge && std::holds_alternative<proto::AuthChallenge>(*challenge));
  c.send(proto::encode(proto::SetCamera{1, 0, proto::WireCamera{}}));
  auto e = errorThenClose(c);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, ErrorCode::UnexpectedMessage);
}

TEST(Handshake, MaxClients) {
  ServerProcess server({"--max-clients", "1"});
  auto first = std::make_unique<ProbeClient>(clientOptions(server));
  try {
    ProbeClient second(clientOptions(server));
    FAIL() << "second client accepted";
  } catch (const probe::ServerError& e) {
    EXPECT_EQ(e.error.code, ErrorCode::ServerFull);
  }
  first->bye();
  EXPECT_TRUE(first->connection().waitForClose(Millis(3000)));
  first.reset();
  // A closed session leaves the count at once; the refused one never took a slot.
  EXPECT_NO_THROW(ProbeClient third(clientOptions(server)));
}

TEST(Handshake, ADroppedClientsSlotIsFreeForItsNextConnection) {
  // A client that vanishes mid-stream and reconnects at once must get in:
  // its Hello comes after its old connection's Bye or close.
  ServerProcess server({"--max-clients", "1"});
  for (int i = 0; i < 20; ++i) {
    try {
      ProbeClient client(clientOptions(server));
      client.sendSettings(quietSettings());
      client.sendCamera(shiftedCamera(client, client.welcome().currentScene, 0.01f * float(i)));
      ASSERT_TRUE(client.nextFrame(Millis(5000))) << "connection " << i;
      if (i % 2) client.bye();  // else the destructor just closes the socket
    } catch (const probe::ServerError& e) {
      ADD_FAILURE() << "connection " << i << " refused: " << e.what();
    }
  }
}

TEST(Handshake, PingPong) {
  ServerProcess server;
  ProbeClient client(clientOptions(server));
  client.ping(0xC0FFEE);
  auto pong = client.nextPong(Millis(2000));
  ASSERT_TRUE(pong);
  EXPECT_EQ(pong->token, 0xC0FFEEu);
}

TEST(Handshake, NetworkBindWithoutTokenNeedsInsecure) {
  ChildProcess server(PAPRSEK_SERVER_BIN, {"--bind", "0.0.0.0", "--port", "0"});
  EXPECT_NE(server.wait(Millis(10000)), 0);
  EXPECT_NE(server.stderrText().find("--insecure"), std::string::npos) << server.stderrText();
}

}  // namespace
}  // namespace paprsek::test
