#include "fake_server.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <turbojpeg.h>
#include <unistd.h>

#include <stdexcept>

namespace paprsek::test {

FakeConnection::~FakeConnection() { ::close(fd_); }

void FakeConnection::send(std::span<const uint8_t> bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // the client left; the test's expectations say the rest
    sent += size_t(n);
  }
}

std::optional<proto::ClientMessage> FakeConnection::receive(Millis timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (buffer_.size() >= proto::kHeaderSize) {
      auto header = proto::parseHeader(
          std::span<const uint8_t, proto::kHeaderSize>(buffer_.data(), proto::kHeaderSize));
      const auto& info = proto::checkHeader(header, proto::Direction::ClientToServer);
      size_t total = proto::kHeaderSize + header.length;
      if (buffer_.size() >= total) {
        auto m = proto::decodeClientMessage(info.type, std::span<const uint8_t>(buffer_).subspan(
                                                           proto::kHeaderSize, header.length));
        buffer_.erase(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(total));
        return m;
      }
    }
    auto left = std::chrono::duration_cast<Millis>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, int(left.count())) != 1) return std::nullopt;
    uint8_t chunk[4096];
    ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return std::nullopt;
    buffer_.insert(buffer_.end(), chunk, chunk + n);
  }
}

bool FakeConnection::handshake(Millis timeout) {
  if (!await<proto::Hello>(timeout)) return false;
  proto::Welcome w;
  w.serverName = "fake";
  for (const char* name : {"spheres", "mirrors", "textured"}) w.scenes.push_back({name, {}, false});
  w.currentScene = 1;
  send(proto::encode(w));
  return true;
}

FakeServer::FakeServer() {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof a;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 8) != 0 ||
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &length) != 0)
    throw std::runtime_error("fake server: cannot listen");
  port_ = ntohs(a.sin_port);
}

FakeServer::~FakeServer() { ::close(fd_); }

std::unique_ptr<FakeConnection> FakeServer::accept(Millis timeout) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, int(timeout.count())) != 1) return nullptr;
  int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  return c < 0 ? nullptr : std::make_unique<FakeConnection>(c);
}

proto::Frame flatFrame(uint32_t number, int width, int height, uint8_t grey) {
  std::vector<uint8_t> pixels(size_t(width) * size_t(height) * 3, grey);
  tjhandle h = tjInitCompress();
  unsigned char* out = nullptr;
  unsigned long size = 0;
  tjCompress2(h, pixels.data(), width, 0, height, TJPF_RGB, &out, &size, TJSAMP_420, 90, 0);
  proto::Frame f;
  f.info.number = number;
  f.info.width = uint16_t(width);
  f.info.height = uint16_t(height);
  f.info.sceneIndex = 1;
  f.jpeg.assign(out, out + size);
  tjFree(out);
  tjDestroy(h);
  return f;
}

}  // namespace paprsek::test
