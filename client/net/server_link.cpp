#include "net/server_link.h"

#include <algorithm>
#include <utility>

#include "auth/hmac.h"
#include "decode/grid_decoder.h"
#include "net/clock.h"
#include "net/message_stream.h"
#include "protocol/asset_assembler.h"

namespace paprsek::client {
namespace {

using Clock = std::chrono::steady_clock;

/// The server sent an Error (it closes the connection after it).
struct ServerSaidError {
  proto::Error error;
};

/// The server wants a token and none was given.
struct TokenMissing {};

Millis left(Clock::time_point deadline) {
  return std::max(Millis(0), std::chrono::duration_cast<Millis>(deadline - Clock::now()));
}

std::string where(const LinkOptions& o) { return o.host + ":" + std::to_string(o.port); }

}  // namespace

const char* linkStateName(LinkState state) {
  switch (state) {
    case LinkState::Connecting:
      return "connecting";
    case LinkState::Connected:
      return "connected";
    case LinkState::Reconnecting:
      return "reconnecting";
    case LinkState::Refused:
      return "refused";
  }
  return "?";
}

/// One connection: the socket, the received bytes, and what arrived.
class ServerLink::Session {
 public:
  explicit Session(ServerLink& link)
      : link_(link),
        socket_(link.options_.host, link.options_.port, link.options_.connectTimeout) {}

  proto::Welcome handshake() {
    const LinkOptions& o = link_.options_;
    auto deadline = Clock::now() + o.handshakeTimeout;
    send(proto::encode(
        proto::Hello{proto::kProtocolVersion, proto::kCapJpeg | proto::kCapGrid, o.clientName}));
    proto::ServerMessage reply = expect(deadline);
    if (auto* challenge = std::get_if<proto::AuthChallenge>(&reply)) {
      if (!o.token) throw TokenMissing{};
      send(proto::encode(proto::AuthResponse{auth::authProof(*o.token, challenge->nonce)}));
      reply = expect(deadline);
    }
    if (auto* error = std::get_if<proto::Error>(&reply)) throw ServerSaidError{*error};
    auto* welcome = std::get_if<proto::Welcome>(&reply);
    if (!welcome)
      throw proto::ProtocolError(
          proto::ErrorCode::UnexpectedMessage, 0,
          std::string("expected Welcome, got ") + proto::messageTypeName(proto::typeOf(reply)));
    return std::move(*welcome);
  }

  /// Sends what is due (or a keep-alive Ping), then waits for the server
  /// or the window and handles whatever arrived.
  void step(uint32_t connection) {
    const LinkOptions& o = link_.options_;
    // The handshake's last read may have brought more than the Welcome.
    while (auto m = stream_.next()) dispatch(std::move(*m), connection);
    link_.wake_.drain();
    for (const auto& m : link_.outgoing_.takeDue(connection)) send(m);
    if (Clock::now() - lastSent_ >= o.pingInterval) send(proto::encode(proto::Ping{clientNowUs()}));
    auto untilPing = o.pingInterval - std::chrono::duration_cast<Millis>(Clock::now() - lastSent_);
    if (!waitReadable(&socket_, link_.wake_, std::max(Millis(1), untilPing))) return;
    readAvailable();
    while (auto m = stream_.next()) dispatch(std::move(*m), connection);
  }

  void send(std::span<const uint8_t> bytes) {
    socket_.sendAll(bytes);
    lastSent_ = Clock::now();
  }

 private:
  void readAvailable() {
    while (size_t n = socket_.receiveSome(chunk_)) {
      stream_.append(std::span<const uint8_t>(chunk_.data(), n));
      if (n < chunk_.size()) break;
    }
  }

  proto::ServerMessage expect(Clock::time_point deadline) {
    for (;;) {
      if (auto m = stream_.next()) return std::move(m->message);
      if (Clock::now() >= deadline)
        throw ConnectionLost("no Welcome within " +
                             std::to_string(link_.options_.handshakeTimeout.count()) + " ms");
      if (waitReadable(&socket_, link_.wake_, std::min(left(deadline), Millis(50))))
        readAvailable();
      if (link_.stopping_) throw ConnectionLost("stopping");
    }
  }

  void dispatch(WireMessage m, uint32_t connection) {
    const proto::MessageType type = proto::typeOf(m.message);
    if (type != proto::MessageType::SceneAssetChunk) assets_.interruptedBy(type);
    if (auto* frame = std::get_if<proto::Frame>(&m.message)) {
      post(ReceivedFrame{frame->info, proto::StreamMode::Jpeg, std::move(frame->jpeg), m.wireBytes,
                         clientNowUs(), connection});
    } else if (auto* gridFrame = std::get_if<proto::GridFrame>(&m.message)) {
      ReceivedFrame r{gridFrame->info, proto::StreamMode::Grid, std::move(gridFrame->grid),
                      m.wireBytes,     clientNowUs(),           connection};
      link_.gridDecoder_.decode(r);  // here, off the window's thread
      post(std::move(r));
    } else if (auto* asset = std::get_if<proto::SceneAsset>(&m.message)) {
      assets_.begin(*asset);
    } else if (auto* chunk = std::get_if<proto::SceneAssetChunk>(&m.message)) {
      if (auto done = assets_.add(*chunk)) postTexture(std::move(*done));
    } else if (auto* stats = std::get_if<proto::Stats>(&m.message)) {
      link_.post(event::StatsArrived{std::move(*stats)});
    } else if (auto* pong = std::get_if<proto::Pong>(&m.message)) {
      link_.post(event::PongArrived{double(clientNowUs() - pong->token) / 1000.0});
    } else if (auto* error = std::get_if<proto::Error>(&m.message)) {
      throw ServerSaidError{std::move(*error)};
    } else {
      throw proto::ProtocolError(
          proto::ErrorCode::UnexpectedMessage, 0,
          std::string(proto::messageTypeName(type)) + " after the handshake");
    }
  }

  void post(ReceivedFrame frame) {
    link_.outgoing_.confirmSettings(frame.info.settingsSequence);
    link_.post(event::FrameArrived{std::move(frame)});
  }

  void postTexture(proto::AssembledAsset asset) {
    try {
      link_.post(decodeTexture(std::move(asset)));
    } catch (const std::runtime_error& e) {
      // The stream goes on; frames that use the texture are rejected by name.
      link_.post(event::Problem{std::string("bad scene asset: ") + e.what()});
    }
  }

  ServerLink& link_;
  TcpSocket socket_;
  MessageStream stream_;
  proto::AssetAssembler assets_;
  std::vector<uint8_t> chunk_ = std::vector<uint8_t>(256 * 1024);
  Clock::time_point lastSent_ = Clock::now();
};

ServerLink::ServerLink(LinkOptions options)
    : options_(std::move(options)), thread_([this] { run(); }) {}

ServerLink::~ServerLink() {
  stopping_ = true;
  wake_.notify();
  thread_.join();
}

std::vector<LinkEvent> ServerLink::takeEvents() {
  std::lock_guard lock(eventsMutex_);
  return std::exchange(events_, {});
}

void ServerLink::post(LinkEvent event) {
  std::lock_guard lock(eventsMutex_);
  events_.push_back(std::move(event));
}

void ServerLink::setStatus(LinkStatus status) { post(event::StatusChanged{std::move(status)}); }

bool ServerLink::pause(Millis delay) {
  auto deadline = Clock::now() + delay;
  while (!stopping_ && Clock::now() < deadline) {
    waitReadable(nullptr, wake_, left(deadline));
    wake_.drain();
  }
  return !stopping_;
}

void ServerLink::runSession() {
  setStatus({LinkState::Connecting, where(options_), 0, false});
  Session session(*this);
  proto::Welcome welcome = session.handshake();
  ++connection_;
  failures_ = 0;
  post(event::Connected{std::move(welcome), connection_});
  setStatus({LinkState::Connected, where(options_), 0, false});
  outgoing_.resendAll();
  while (!stopping_) session.step(connection_);
  session.send(proto::encode(proto::Bye{}));
}

void ServerLink::run() {
  while (!stopping_) {
    LinkStatus lost{LinkState::Reconnecting, "", 0, false};
    try {
      runSession();
      break;  // only a stop ends a session without an exception
    } catch (const ConnectionLost& e) {
      lost.detail = e.what();
    } catch (const proto::ProtocolError& e) {
      lost.detail = std::string("bad message from the server: ") + e.what();
      post(event::Problem{lost.detail});
    } catch (const TokenMissing&) {
      lost = {LinkState::Refused, "the server requires a token (--token)", 0, true};
    } catch (const ServerSaidError& e) {
      const proto::Error& error = e.error;
      lost.detail = error.text;
      using proto::ErrorCode;
      if (error.code == ErrorCode::VersionMismatch || error.code == ErrorCode::AuthFailed) {
        lost = {LinkState::Refused, error.text, 0, true};
      } else if (error.code == ErrorCode::ServerFull) {
        lost.state = LinkState::Refused;
      } else if (error.messageType == uint16_t(proto::MessageType::SetSettings)) {
        post(event::SettingsRefused{error, outgoing_.rollBackUnconfirmed()});
        failures_ = 0;  // not the server's fault: reconnect at once
      } else {
        post(event::Problem{std::string("server error: ") + error.text});
      }
    } catch (const std::exception& e) {
      lost.detail = e.what();
    }
    if (stopping_) break;
    if (lost.final) {
      setStatus(lost);
      while (pause(Millis(1000))) {
      }
      break;
    }
    int doublings = std::min(failures_++, 16);
    auto delay = std::min(options_.backoffMax, options_.backoffFirst * (1 << doublings));
    lost.retryInMs = int(delay.count());
    setStatus(lost);
    if (!pause(delay)) break;
  }
}

}  // namespace paprsek::client
