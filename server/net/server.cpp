#include "net/server.h"

#include <spdlog/spdlog.h>

#include "net/session.h"
#include "net/wire_convert.h"
#include "protocol/codec.h"

namespace paprsek::net {
namespace {

std::vector<uint8_t> welcomeMessage(const SceneCatalog& catalog, const std::string& name) {
  proto::Welcome w;
  w.capabilities = proto::kCapJpeg | proto::kCapGrid;
  w.currentScene = uint16_t(catalog.initialIndex());
  w.serverName = name;
  for (size_t i = 0; i < catalog.size(); ++i) {
    const CatalogScene& s = catalog.at(i);
    w.scenes.push_back({s.name, toWireCamera(s.scene->camera), s.animated});
  }
  return proto::encode(w);
}

tcp::endpoint bindEndpoint(const ServerOptions& o) {
  boost::system::error_code ec;
  auto address = asio::ip::make_address(o.bind, ec);
  if (ec) throw std::runtime_error("--bind: '" + o.bind + "' is not an IP address");
  return {address, o.port};
}

}  // namespace

Server::Server(const ServerOptions& options, SceneCatalog catalog)
    : options_(options),
      catalog_(std::move(catalog)),
      acceptor_(io_, bindEndpoint(options)),
      signals_(io_, SIGINT, SIGTERM),
      stopTimer_(io_),
      pool_(makeThreadPool(options.threads)),
      encoder_(2),
      // Two frames per thread: while one frame is in its serial steps or
      // between tiles, another's tiles keep the core busy (4 clients on 2
      // threads, bench/stream_bench.py: 0.87x to 0.93x one client's rate
      // with one frame per thread, 1.02x with two).
      scheduler_(*pool_, encoder_,
                 options.framesAtOnce > 0 ? options.framesAtOnce : 2 * pool_->threadCount()),
      registry_(options.maxClients),
      authLimiter_(options.authFailures, options.authWindow),
      context_{catalog_,
               scheduler_,
               registry_,
               options.token,
               welcomeMessage(catalog_, options.name),
               options.limits,
               authLimiter_} {}

Server::~Server() {
  scheduler_.stop();
  encoder_.stop();
}

void Server::run() {
  asio::co_spawn(io_, acceptLoop(), asio::detached);
  signals_.async_wait([this](boost::system::error_code ec, int signal) {
    if (ec) return;
    spdlog::info("signal {}: shutting down", signal);
    beginStop();
  });
  io_.run();
}

void Server::stop() {
  asio::post(io_, [this] { beginStop(); });
}

asio::awaitable<void> Server::acceptLoop() {
  for (;;) {
    boost::system::error_code ec;
    tcp::socket socket = co_await acceptor_.async_accept(
        asio::make_strand(io_), asio::redirect_error(asio::use_awaitable, ec));
    if (stopping_) co_return;
    if (ec) {  // e.g. out of file descriptors: back off a little
      spdlog::warn("accept: {}", ec.message());
      asio::steady_timer backoff(io_, std::chrono::milliseconds(100));
      co_await backoff.async_wait(asio::redirect_error(asio::use_awaitable, ec));
      continue;
    }
    socket.set_option(tcp::no_delay(true), ec);
    if (options_.sendBuffer > 0)
      socket.set_option(asio::socket_base::send_buffer_size(options_.sendBuffer), ec);
    bool full = !registry_.acceptsConnection();
    auto session = std::make_shared<Session>(std::move(socket), context_, full);
    registry_.add(session);
    session->start();
  }
}

void Server::beginStop() {
  if (stopping_) return;
  stopping_ = true;
  boost::system::error_code ec;
  acceptor_.close(ec);
  signals_.cancel(ec);
  auto sessions = registry_.all();
  for (auto& s : sessions) s->shutdown();  // cancels their renders at once
  scheduler_.stop();
  encoder_.stop();
  waitForSessions(Clock::now() + std::chrono::seconds(3));
}

void Server::waitForSessions(Clock::time_point deadline) {
  if (registry_.open().load() == 0 || Clock::now() >= deadline) {
    io_.stop();
    return;
  }
  stopTimer_.expires_after(std::chrono::milliseconds(20));
  stopTimer_.async_wait([this, deadline](boost::system::error_code) { waitForSessions(deadline); });
}

}  // namespace paprsek::net
