// The session's write side (a bounded queue under a write deadline) and
// its close sequence: Error first (if any), then shutdown(send), a short
// linger, close. All on the session's strand.

#include <spdlog/spdlog.h>

#include "net/session.h"

namespace paprsek::net {
namespace {

using proto::ErrorCode;

// After our last write, how long the client has to read the Error and close.
constexpr auto kLinger = std::chrono::milliseconds(1000);
// Once closing, the longest a session may stay open whatever the client does.
constexpr auto kCloseDeadline = std::chrono::milliseconds(3000);

}  // namespace

void Session::send(std::vector<uint8_t> message) { queue({std::move(message), nullptr}); }

void Session::send(SharedBytes messages) { queue({{}, std::move(messages)}); }

void Session::queue(Outgoing out) {
  if (closing_ || closed_) return;
  if (writes_.size() >= context_.limits.maxQueuedMessages)
    return dropSlowConsumer("write queue full (" +
                            std::to_string(context_.limits.maxQueuedMessages) + " messages)");
  writes_.push_back(std::move(out));
  if (!writing_) writeNext();
}

void Session::writeNext() {
  if (writes_.empty()) {
    writing_ = false;
    writeDeadline_.cancel();
    if (closing_) finishWrites();
    return;
  }
  writing_ = true;
  armWriteDeadline();
  asio::async_write(socket_,
                    asio::buffer(writes_.front().bytes().data(), writes_.front().bytes().size()),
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

void Session::armWriteDeadline() {
  writeDeadline_.expires_after(context_.limits.write);
  writeDeadline_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (ec || !self->writing_ || self->closed_) return;
    self->dropSlowConsumer("a write made no progress for " +
                           std::to_string(self->context_.limits.write.count()) + " ms");
  });
}

void Session::dropSlowConsumer(const std::string& why) {
  // An Error would wait behind the writes the client is not reading.
  spdlog::warn("{}: client is not reading: {} ({})", peer_, why,
               proto::errorCodeName(ErrorCode::SlowConsumer));
  writes_.clear();
  peerDone_ = true;
  beginClose();
  closeNow();
}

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
  context_.registry.release(this);
  deadline_.cancel();
  closeAfter(kCloseDeadline);
  if (!writing_) finishWrites();
}

void Session::finishWrites() {
  if (closed_) return;
  if (peerDone_) return closeNow();
  boost::system::error_code ec;
  socket_.shutdown(tcp::socket::shutdown_send, ec);
  closeAfter(kLinger);
}

void Session::closeAfter(std::chrono::milliseconds delay) {
  linger_.expires_after(delay);
  linger_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (ec != asio::error::operation_aborted) self->closeNow();
  });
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
  writeDeadline_.cancel();
  linger_.cancel();
  context_.registry.remove(this);
  spdlog::info("{}: closed", peer_);
}

}  // namespace paprsek::net
