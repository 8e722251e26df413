#include "net/session.h"

#include <spdlog/spdlog.h>

#include "auth/hmac.h"

namespace paprsek::net {
namespace {

using proto::ErrorCode;
using proto::MessageType;
using proto::ProtocolError;

tcp::endpoint remoteEndpoint(const tcp::socket& socket) {
  boost::system::error_code ec;
  auto endpoint = socket.remote_endpoint(ec);
  return ec ? tcp::endpoint() : endpoint;
}

ProtocolError serverFull() {
  return ProtocolError(ErrorCode::ServerFull, 0,
                       "server full: no more clients accepted (--max-clients)");
}

std::string ms(std::chrono::milliseconds t) { return std::to_string(t.count()) + " ms"; }

}  // namespace

Session::Session(tcp::socket socket, ServerContext& context, bool full)
    : socket_(std::move(socket)),
      strand_(socket_.get_executor()),
      context_(context),
      stream_(context.catalog, context.registry.admitted(), context.catalog.initialIndex(),
              Clock::now()),
      deadline_(strand_),
      writeDeadline_(strand_),
      linger_(strand_),
      full_(full) {
  tcp::endpoint remote = remoteEndpoint(socket_);
  peerAddress_ = remote.address().to_string();
  peer_ = peerAddress_ + ":" + std::to_string(remote.port());
}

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
    if (full_) throw serverFull();
    co_await handshake();
    for (;;) {
      proto::ClientMessage message = co_await readMessage(true);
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
  armDeadline(context_.limits.handshake, "no handshake within " + ms(context_.limits.handshake));
  proto::ClientMessage first = co_await readMessage(false);
  auto* hello = std::get_if<proto::Hello>(&first);
  if (!hello)
    throw ProtocolError(ErrorCode::UnexpectedMessage, uint16_t(typeOf(first)),
                        std::string(messageTypeName(typeOf(first))) + ": expected Hello first");
  if (hello->version != proto::kProtocolVersion)
    throw ProtocolError(ErrorCode::VersionMismatch, uint16_t(MessageType::Hello),
                        "Hello: protocol version " + std::to_string(hello->version) +
                            " not supported; this server speaks version " +
                            std::to_string(proto::kProtocolVersion));
  clientCapabilities_ = hello->capabilities;
  co_await admit();
  if (context_.token) co_await authenticate();
  welcomed_ = true;
  armDeadline(context_.limits.idle, "no message for " + ms(context_.limits.idle) +
                                        " (idle; a Ping keeps a session open)");
  spdlog::info("{}: welcome '{}'", peer_, hello->clientName);
  send(context_.welcome);
  context_.scheduler.add(shared_from_this());
}

asio::awaitable<void> Session::admit() {
  // A client that drops a connection and at once opens the next can have
  // its new Hello seen before its old socket's close (the two travel apart
  // through the kernel): a short grace lets that slot come free first.
  constexpr auto kGrace = std::chrono::milliseconds(250);
  constexpr auto kRetry = std::chrono::milliseconds(10);
  asio::steady_timer retry(strand_);
  for (auto waited = std::chrono::milliseconds(0);; waited += kRetry) {
    if (closing_) throw Closing{};  // timed out or shut down meanwhile
    if (context_.registry.admit(this)) co_return;
    if (waited >= kGrace) throw serverFull();
    retry.expires_after(kRetry);
    co_await retry.async_wait(asio::use_awaitable);
  }
}

asio::awaitable<void> Session::authenticate() {
  auto wait = context_.authLimiter.retryAfter(peerAddress_, Clock::now());
  if (wait.count() > 0)
    throw ProtocolError(ErrorCode::AuthFailed, uint16_t(MessageType::Hello),
                        "Hello: too many failed token attempts from " + peerAddress_ +
                            "; try again in " + ms(wait));
  auth::Nonce nonce = auth::randomNonce();
  send(proto::encode(proto::AuthChallenge{nonce}));
  proto::ClientMessage reply = co_await readMessage(false);
  auto* response = std::get_if<proto::AuthResponse>(&reply);
  if (!response)
    throw ProtocolError(ErrorCode::UnexpectedMessage, uint16_t(typeOf(reply)),
                        std::string(messageTypeName(typeOf(reply))) +
                            ": expected AuthResponse to the AuthChallenge");
  if (!auth::constantTimeEqual(auth::authProof(*context_.token, nonce), response->proof)) {
    context_.authLimiter.failed(peerAddress_, Clock::now());
    throw ProtocolError(ErrorCode::AuthFailed, uint16_t(MessageType::AuthResponse),
                        "AuthResponse: wrong token");
  }
}

void Session::armDeadline(std::chrono::milliseconds after, std::string text) {
  uint64_t armed = ++deadlineArmed_;
  deadlineText_ = std::move(text);
  deadline_.expires_after(after);
  deadline_.async_wait([self = shared_from_this(), armed](boost::system::error_code ec) {
    if (ec || armed != self->deadlineArmed_) return;
    self->fail(ErrorCode::Timeout, 0, self->deadlineText_);
  });
}

asio::awaitable<proto::ClientMessage> Session::readMessage(bool timed) {
  // Waits for the first byte under the idle (or handshake) deadline; the
  // rest of the message then has the message deadline.
  size_t got = co_await socket_.async_read_some(asio::buffer(header_), asio::use_awaitable);
  if (closing_) throw Closing{};
  const auto& limits = context_.limits;
  if (timed)
    armDeadline(limits.message,
                "message not complete within " + ms(limits.message) + " (slow sender)");
  if (got < header_.size())
    co_await asio::async_read(socket_, asio::buffer(header_.data() + got, header_.size() - got),
                              asio::use_awaitable);
  if (closing_) throw Closing{};
  proto::Header header = proto::parseHeader(header_);
  const proto::MessageTypeInfo& info = proto::checkHeader(header, proto::Direction::ClientToServer);
  if (timed) deadlineText_ = std::string(info.name) + ": " + deadlineText_;
  payload_.resize(header.length);  // within the type's cap: at most a few hundred bytes
  co_await asio::async_read(socket_, asio::buffer(payload_), asio::use_awaitable);
  if (closing_) throw Closing{};
  if (timed)
    armDeadline(limits.idle,
                "no message for " + ms(limits.idle) + " (idle; a Ping keeps a session open)");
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

// ---- StreamClient

std::optional<RenderJob> Session::takeJob(Clock::time_point& wakeAt) {
  return stream_.takeJob(wakeAt);
}

bool Session::rendered(RenderJob& job) { return stream_.rendered(job); }

void Session::encoded(RenderJob& job, std::span<const uint8_t> encoded, double encodeMs) {
  auto finished = stream_.finishFrame(job, encoded, encodeMs);
  context_.scheduler.notify();  // the job's buffer is free again
  if (!finished) return;
  asio::post(strand_, [self = shared_from_this(), f = std::move(*finished)]() mutable {
    if (f.assets) self->send(std::move(f.assets));
    self->send(std::move(f.frame));
    self->send(std::move(f.stats));
  });
}

void Session::failed(RenderJob& job, bool duringRender, ErrorCode code, const std::string& what) {
  stream_.abandon(job, duringRender);
  asio::post(strand_, [self = shared_from_this(), code, what] { self->fail(code, 0, what); });
}

}  // namespace paprsek::net
