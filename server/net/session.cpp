#include "net/session.h"

#include <spdlog/spdlog.h>

#include "auth/hmac.h"

namespace paprsek::net {
namespace {

using proto::ErrorCode;
using proto::MessageType;
using proto::ProtocolError;

// Frames are bounded by credits; this bounds everything else (pongs, ...)
// for a client that stops reading.
constexpr size_t kMaxQueuedMessages = 64;
constexpr auto kLinger = std::chrono::seconds(1);

std::string peerName(const tcp::socket& socket) {
  boost::system::error_code ec;
  auto endpoint = socket.remote_endpoint(ec);
  if (ec) return "unknown peer";
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

}  // namespace

Session::Session(tcp::socket socket, ServerContext& context, bool full)
    : socket_(std::move(socket)),
      strand_(socket_.get_executor()),
      context_(context),
      stream_(context.catalog, context.registry.count(), context.catalog.initialIndex(),
              Clock::now()),
      deadline_(strand_),
      linger_(strand_),
      full_(full),
      peer_(peerName(socket_)) {}

void Session::start() {
  auto self = shared_from_this();
  asio::co_spawn(
      strand_, [self]() -> asio::awaitable<void> { co_await self->run(); }, asio::detached);
}

void Session::shutdown() {
  stream_.close();
  asio::post(strand_, [self = shared_from_this()] {
    self->fail(ErrorCode::ShuttingDown, 0, "server shutting down");
  });
}

// ---- the read side

asio::awaitable<void> Session::run() {
  try {
    if (full_)
      throw ProtocolError(ErrorCode::ServerFull, 0,
                          "server full: no more clients accepted (--max-clients)");
    co_await handshake();
    for (;;) {
      proto::ClientMessage message = co_await readMessage();
      if (std::holds_alternative<proto::Bye>(message)) {
        spdlog::info("{}: bye", peer_);
        beginClose();
        break;
      }
      handle(message);
    }
  } catch (const Closing&) {
  } catch (const ProtocolError& e) {
    fail(e.code(), e.messageType(), e.what());
  } catch (const boost::system::system_error& e) {
    // The peer went away, or our own close ended the read: nothing to say.
    spdlog::debug("{}: {}", peer_, e.what());
    peerDone_ = true;
    beginClose();
  } catch (const std::exception& e) {
    fail(ErrorCode::Internal, 0, e.what());
  } catch (...) {
    fail(ErrorCode::Internal, 0, "internal error");
  }
  co_await drain();
}

asio::awaitable<void> Session::handshake() {
  armHandshakeDeadline();
  proto::ClientMessage first = co_await readMessage();
  auto* hello = std::get_if<proto::Hello>(&first);
  if (!hello)
    throw ProtocolError(ErrorCode::UnexpectedMessage, uint16_t(typeOf(first)),
                        std::string(messageTypeName(typeOf(first))) + ": expected Hello first");
  if (hello->version != proto::kProtocolVersion)
    throw ProtocolError(ErrorCode::VersionMismatch, uint16_t(MessageType::Hello),
                        "Hello: protocol version " + std::to_string(hello->version) +
                            " not supported; this server speaks version " +
                            std::to_string(proto::kProtocolVersion));
  if (context_.token) {
    auth::Nonce nonce = auth::randomNonce();
    send(proto::encode(proto::AuthChallenge{nonce}));
    proto::ClientMessage reply = co_await readMessage();
    auto* response = std::get_if<proto::AuthResponse>(&reply);
    if (!response)
      throw ProtocolError(ErrorCode::UnexpectedMessage, uint16_t(typeOf(reply)),
                          std::string(messageTypeName(typeOf(reply))) +
                              ": expected AuthResponse to the AuthChallenge");
    if (!auth::constantTimeEqual(auth::authProof(*context_.token, nonce), response->proof))
      throw ProtocolError(ErrorCode::AuthFailed, uint16_t(MessageType::AuthResponse),
                          "AuthResponse: wrong token");
  }
  deadline_.cancel();
  welcomed_ = true;
  spdlog::info("{}: welcome '{}'", peer_, hello->clientName);
  send(context_.welcome);
  context_.scheduler.add(shared_from_this());
}

void Session::armHandshakeDeadline() {
  deadline_.expires_after(context_.handshakeTimeout);
  deadline_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (ec || self->welcomed_) return;
    self->fail(
        ErrorCode::Timeout, 0,
        "no handshake within " + std::to_string(self->context_.handshakeTimeout.count()) + " ms");
  });
}

asio::awaitable<proto::ClientMessage> Session::readMessage() {
  co_await asio::async_read(socket_, asio::buffer(header_), asio::use_awaitable);
  if (closing_) throw Closing{};
  proto::Header header = proto::parseHeader(header_);
  const proto::MessageTypeInfo& info = proto::checkHeader(header, proto::Direction::ClientToServer);
  payload_.resize(header.length);  // within the type's cap: at most a few hundred bytes
  co_await asio::async_read(socket_, asio::buffer(payload_), asio::use_awaitable);
  if (closing_) throw Closing{};
  co_return proto::decodeClientMessage(info.type, payload_);
}

asio::awaitable<void> Session::drain() {
  // Read and discard until the peer closes or the linger timer closes the
  // socket: closing with unread input would reset the connection and could
  // destroy the Error message on its way.
  std::array<uint8_t, 1024> scratch;
  boost::system::error_code ec;
  while (!closed_ && !peerDone_) {
    co_await socket_.async_read_some(asio::buffer(scratch),
                                     asio::redirect_error(asio::use_awaitable, ec));
    if (ec) peerDone_ = true;
  }
  if (!writing_) closeNow();
}

// ---- the write side

void Session::send(std::vector<uint8_t> message) {
  if (closing_ || closed_) return;
  if (writes_.size() >= kMaxQueuedMessages) {
    writes_.resize(writing_ ? 1 : 0);  // the front one may be on its way
    fail(ErrorCode::SlowConsumer, 0, "client is not reading: write queue full");
    return;
  }
  writes_.push_back(std::move(message));
  if (!writing_) writeNext();
}

void Session::writeNext() {
  if (writes_.empty()) {
    writing_ = false;
    if (closing_) finishWrites();
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(writes_.front()),
                    [self = shared_from_this()](boost::system::error_code ec, size_t) {
                      if (ec) {
                        self->writes_.clear();
                        self->writing_ = false;
                        self->peerDone_ = true;
                        self->beginClose();
                        self->closeNow();
                        return;
                      }
                      self->writes_.pop_front();
                      self->writeNext();
                    });
}

// ---- closing: Error (if any) first, then shutdown(send), linger, close

void Session::fail(ErrorCode code, uint16_t type, const std::string& text) {
  if (closing_) return;
  spdlog::warn("{}: {} ({})", peer_, text, proto::errorCodeName(code));
  send(proto::encode(proto::Error{code, type, text}));
  beginClose();
}

void Session::beginClose() {
  if (closing_) return;
  closing_ = true;
  stream_.close();
  context_.scheduler.remove(this);
  deadline_.cancel();
  if (!writing_) finishWrites();
}

void Session::finishWrites() {
  if (closed_) return;
  if (peerDone_) return closeNow();
  boost::system::error_code ec;
  socket_.shutdown(tcp::socket::shutdown_send, ec);
  linger_.expires_after(kLinger);
  linger_.async_wait([self = shared_from_this()](boost::system::error_code) { self->closeNow(); });
}

void Session::closeNow() {
  if (closed_) return;
  closed_ = true;
  closing_ = true;
  stream_.close();
  context_.scheduler.remove(this);
  boost::system::error_code ec;
  socket_.close(ec);
  deadline_.cancel();
  linger_.cancel();
  context_.registry.remove(this);
  spdlog::info("{}: closed", peer_);
}

// ---- StreamClient

std::optional<RenderJob> Session::takeJob(Clock::time_point now, Clock::time_point& wakeAt) {
  return stream_.takeJob(now, wakeAt);
}

bool Session::rendered(RenderJob& job) { return stream_.rendered(job); }

void Session::encoded(RenderJob& job, std::span<const uint8_t> jpeg, double encodeMs) {
  auto messages = stream_.finishFrame(job, jpeg, encodeMs);
  context_.scheduler.notify();  // the job's buffer is free again
  if (!messages) return;
  asio::post(strand_, [self = shared_from_this(), m = std::move(*messages)]() mutable {
    for (auto& message : m) self->send(std::move(message));
  });
}

void Session::failed(RenderJob& job, bool duringRender, ErrorCode code, const std::string& what) {
  stream_.abandon(job, duringRender);
  asio::post(strand_, [self = shared_from_this(), code, what] { self->fail(code, 0, what); });
}

}  // namespace paprsek::net
