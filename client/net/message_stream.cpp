#include "net/message_stream.h"

namespace paprsek::client {

void MessageStream::append(std::span<const uint8_t> bytes) {
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<WireMessage> MessageStream::next() {
  std::span<const uint8_t> pending = std::span<const uint8_t>(buffer_).subspan(start_);
  if (pending.size() < proto::kHeaderSize) return std::nullopt;
  auto header = proto::parseHeader(pending.first<proto::kHeaderSize>());
  const proto::MessageTypeInfo& info = proto::checkHeader(header, proto::Direction::ServerToClient);
  uint64_t total = uint64_t(proto::kHeaderSize) + header.length;
  if (pending.size() < total) {
    // Compact, then make room for the whole message (its length is capped).
    buffer_.erase(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(start_));
    start_ = 0;
    buffer_.reserve(size_t(total));
    return std::nullopt;
  }
  WireMessage out{
      proto::decodeServerMessage(info.type, pending.subspan(proto::kHeaderSize, header.length)),
      total};
  start_ += size_t(total);
  return out;
}

}  // namespace paprsek::client
