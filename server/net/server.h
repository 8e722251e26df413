#pragma once
// The render server: accepts clients on one address, gives each a session,
// and shares one render pool between them through the scheduler.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "net/asio.h"
#include "net/encoder_stage.h"
#include "net/scene_catalog.h"
#include "net/scheduler.h"
#include "net/server_context.h"
#include "net/session_registry.h"
#include "render/core/thread_pool.h"

namespace paprsek::net {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  uint16_t port = 0;     // 0: any free port
  int threads = 0;       // render threads; 0: all cores
  int framesAtOnce = 0;  // frames of different clients rendered concurrently; 0: two per thread
  std::optional<std::string> token;
  int maxClients = 16;
  int sendBuffer = 0;  // each client socket's kernel send buffer in bytes; 0: the system's
  SessionLimits limits;
  int authFailures = 5;  // wrong tokens per address within authWindow
  std::chrono::milliseconds authWindow{60000};
  std::string name = "paprsek-server";
};

class Server {
 public:
  /// Binds and listens; throws on failure (address in use, bad address).
  Server(const ServerOptions& options, SceneCatalog catalog);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  tcp::endpoint endpoint() const { return acceptor_.local_endpoint(); }
  /// Serves on the calling thread until SIGINT, SIGTERM or stop().
  void run();
  /// Thread-safe. Sessions get Error(ShuttingDown); run() then returns.
  void stop();

 private:
  asio::awaitable<void> acceptLoop();
  void beginStop();
  void waitForSessions(Clock::time_point deadline);

  ServerOptions options_;
  SceneCatalog catalog_;
  asio::io_context io_;
  tcp::acceptor acceptor_;
  asio::signal_set signals_;
  asio::steady_timer stopTimer_;
  std::unique_ptr<ThreadPool> pool_;
  EncoderStage encoder_;
  Scheduler scheduler_;
  SessionRegistry registry_;
  AuthLimiter authLimiter_;
  ServerContext context_;
  bool stopping_ = false;
};

}  // namespace paprsek::net
