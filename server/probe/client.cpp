#include "probe/client.h"

#include "auth/hmac.h"
#include "probe/grid_image.h"
#include "probe/jpeg_decode.h"

namespace paprsek::probe {
namespace {

using Clock = std::chrono::steady_clock;

Millis left(Clock::time_point deadline) {
  auto ms = std::chrono::duration_cast<Millis>(deadline - Clock::now());
  return ms.count() < 0 ? Millis(0) : ms;
}

[[noreturn]] void unexpected(const proto::ServerMessage& m, const char* waitingFor) {
  if (auto* e = std::get_if<proto::Error>(&m)) throw ServerError(*e);
  throw ConnectionError(std::string("expected ") + waitingFor + ", got " +
                        proto::messageTypeName(proto::typeOf(m)));
}

}  // namespace

std::optional<proto::Value> ReceivedFrame::stat(proto::StatKey key) const {
  if (!stats) return std::nullopt;
  for (const proto::StatEntry& e : stats->entries)
    if (e.key == uint16_t(key)) return e.value;
  return std::nullopt;
}

Image8 ReceivedFrame::picture() const {
  if (!grid) return decodeFrameJpeg(jpeg, info.width, info.height);
  return reconstructGridFrame(gridBytes, info, textures.get());
}

ProbeClient::ProbeClient(const ClientOptions& options, uint16_t version)
    : connection_(options.host, options.port, options.timeout, options.receiveBuffer),
      autoAck_(options.autoAck) {
  handshake(options, version);
}

proto::ServerMessage ProbeClient::expectMessage(Millis timeout, const char* waitingFor) {
  auto m = receive(timeout);
  if (!m)
    throw ConnectionError(std::string("no ") + waitingFor + " within " +
                          std::to_string(timeout.count()) + " ms");
  return std::move(*m);
}

void ProbeClient::handshake(const ClientOptions& options, uint16_t version) {
  auto deadline = Clock::now() + options.timeout;
  send(proto::encode(proto::Hello{version, proto::kCapJpeg | proto::kCapGrid, options.name}));
  proto::ServerMessage reply = expectMessage(left(deadline), "Welcome");
  if (auto* challenge = std::get_if<proto::AuthChallenge>(&reply)) {
    if (!options.token) throw TokenRequired();
    connection_.send(
        proto::encode(proto::AuthResponse{auth::authProof(*options.token, challenge->nonce)}));
    reply = expectMessage(left(deadline), "Welcome");
  }
  auto* welcome = std::get_if<proto::Welcome>(&reply);
  if (!welcome) unexpected(reply, "Welcome");
  welcome_ = std::move(*welcome);
}

uint64_t ProbeClient::nowUs() const {
  return uint64_t(
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - epoch_).count());
}

uint32_t ProbeClient::sendCamera(const proto::WireCamera& camera) {
  send(proto::encode(proto::SetCamera{++cameraSequence_, nowUs(), camera}));
  return cameraSequence_;
}

uint32_t ProbeClient::sendSettings(std::vector<proto::SettingEntry> entries) {
  send(proto::encode(proto::SetSettings{++settingsSequence_, std::move(entries)}));
  return settingsSequence_;
}

void ProbeClient::selectScene(uint16_t index) { send(proto::encode(proto::SelectScene{index})); }

void ProbeClient::ping(uint64_t token) { send(proto::encode(proto::Ping{token})); }

void ProbeClient::ack(uint32_t frameNumber) { send(proto::encode(proto::FrameAck{frameNumber})); }

void ProbeClient::bye() { send(proto::encode(proto::Bye{})); }

void ProbeClient::keepAlive(Millis quiet) {
  if (Clock::now() - lastSent_ >= quiet) ping(nowUs());
}

void ProbeClient::send(const std::vector<uint8_t>& message) {
  connection_.send(message);
  lastSent_ = Clock::now();
}

std::optional<proto::ServerMessage> ProbeClient::receive(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    auto m = connection_.receive(left(deadline));
    if (!m) return m;
    if (auto* asset = std::get_if<proto::SceneAsset>(&*m))
      assets_.onAsset(*asset);
    else if (auto* chunk = std::get_if<proto::SceneAssetChunk>(&*m))
      assets_.onChunk(*chunk);
    else {
      assets_.onOtherMessage(proto::typeOf(*m));
      return m;
    }
  }
}

ReceivedFrame ProbeClient::received(proto::FrameInfo info, uint64_t wireBytes) {
  ReceivedFrame r;
  r.receivedUs = nowUs();
  r.info = info;
  r.wireBytes = wireBytes;
  if (lastTimedCamera_ != r.info.cameraSequence) {
    lastTimedCamera_ = r.info.cameraSequence;
    r.latencyMs = double(r.receivedUs - r.info.clientTimeUs) / 1000.0;
  }
  return r;
}

std::optional<ReceivedFrame> ProbeClient::nextFrame(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    auto m = receive(left(deadline));
    if (!m) return std::nullopt;
    std::optional<ReceivedFrame> r;
    if (auto* frame = std::get_if<proto::Frame>(&*m)) {
      r = received(frame->info, proto::kHeaderSize + proto::kFrameInfoSize + frame->jpeg.size());
      r->jpeg = std::move(frame->jpeg);
    } else if (auto* g = std::get_if<proto::GridFrame>(&*m)) {
      r = received(g->info, proto::kHeaderSize + proto::kFrameInfoSize + g->grid.size());
      r->grid = true;
      r->gridBytes = std::move(g->grid);
      r->textures = assets_.textures(g->info.sceneIndex);
    } else if (auto* e = std::get_if<proto::Error>(&*m)) {
      throw ServerError(*e);
    } else {
      continue;  // a stray Stats or Pong
    }
    if (autoAck_) ack(r->info.number);
    awaitStats(*r, left(deadline) + Millis(1000));
    return r;
  }
}

void ProbeClient::awaitStats(ReceivedFrame& frame, Millis timeout) {
  // The server sends a frame's Stats right after it.
  auto m = receive(timeout);
  if (!m) return;
  if (auto* stats = std::get_if<proto::Stats>(&*m);
      stats && stats->frameNumber == frame.info.number)
    frame.stats = std::move(*stats);
  else if (auto* e = std::get_if<proto::Error>(&*m))
    throw ServerError(*e);
}

std::optional<proto::Pong> ProbeClient::nextPong(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    auto m = receive(left(deadline));
    if (!m) return std::nullopt;
    if (auto* pong = std::get_if<proto::Pong>(&*m)) return *pong;
    if (auto* e = std::get_if<proto::Error>(&*m)) throw ServerError(*e);
    if (!autoAck_) continue;
    if (auto* f = std::get_if<proto::Frame>(&*m)) ack(f->info.number);
    if (auto* g = std::get_if<proto::GridFrame>(&*m)) ack(g->info.number);
  }
}

}  // namespace paprsek::probe
