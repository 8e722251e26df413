#pragma once
// One client connection on its own strand: the handshake, then messages
// in, frames out. Reads run as a coroutine under deadlines (handshake,
// whole message, idle); writes go through a bounded queue under a write
// deadline. Any bad input ends the session with an Error message, then a
// close; nothing a client sends can throw out of here.

#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "net/asio.h"
#include "net/server_context.h"
#include "net/stream_state.h"
#include "protocol/codec.h"

namespace paprsek::net {

class Session final : public StreamClient, public std::enable_shared_from_this<Session> {
 public:
  /// `socket` must run on its own strand. A session made with `full` only
  /// tells the client the server is full.
  Session(tcp::socket socket, ServerContext& context, bool full);

  void start();
  /// Server stopping: no more frames; Error(ShuttingDown), then close.
  /// Callable from any thread.
  void shutdown();

  // StreamClient: called on the scheduler's and encoder's threads.
  std::optional<RenderJob> takeJob(Clock::time_point& wakeAt) override;
  bool rendered(RenderJob& job) override;
  void encoded(RenderJob& job, std::span<const uint8_t> encoded, double encodeMs) override;
  void failed(RenderJob& job, bool duringRender, proto::ErrorCode code,
              const std::string& what) override;

 private:
  struct Closing {};  // thrown by readMessage once the session is closing
  /// One queued write: a message of its own, or bytes shared with other
  /// sessions (a scene's assets, one or more whole messages).
  struct Outgoing {
    std::vector<uint8_t> owned;
    SharedBytes shared;
    std::span<const uint8_t> bytes() const {
      return shared ? std::span<const uint8_t>(*shared) : std::span<const uint8_t>(owned);
    }
  };

  asio::awaitable<void> run();
  asio::awaitable<void> handshake();
  asio::awaitable<void> authenticate();
  /// Takes a --max-clients slot, waiting a moment for one to free up.
  asio::awaitable<void> admit();
  /// One whole message. After the handshake (`timed`), the message deadline
  /// runs from its first byte and the idle deadline from its last.
  asio::awaitable<proto::ClientMessage> readMessage(bool timed);
  asio::awaitable<void> drain();
  /// Closes the session with Timeout and `text` unless re-armed first.
  void armDeadline(std::chrono::milliseconds after, std::string text);

  // session_handlers.cpp: one per message after the handshake.
  void handle(const proto::ClientMessage& message);
  void onCamera(const proto::SetCamera& m);
  void onSettings(const proto::SetSettings& m);
  void onScene(const proto::SelectScene& m);
  void onAck(const proto::FrameAck& m);

  // session_write.cpp: the write side and the close sequence (all on the
  // strand).
  void send(std::vector<uint8_t> message);
  void send(SharedBytes messages);
  void queue(Outgoing out);
  void writeNext();
  void armWriteDeadline();
  /// The client is not reading: nothing more can reach it, close at once.
  void dropSlowConsumer(const std::string& why);
  void fail(proto::ErrorCode code, uint16_t type, const std::string& text);
  void beginClose();
  void finishWrites();
  void closeAfter(std::chrono::milliseconds delay);
  void closeNow();

  tcp::socket socket_;
  asio::any_io_executor strand_;
  ServerContext& context_;
  StreamState stream_;
  asio::steady_timer deadline_;       // handshake, message, idle
  asio::steady_timer writeDeadline_;  // the write in progress
  asio::steady_timer linger_;         // the close, once closing
  uint64_t deadlineArmed_ = 0;        // tells a stale expiry from the current one
  std::string deadlineText_;
  std::array<uint8_t, proto::kHeaderSize> header_{};
  std::vector<uint8_t> payload_;  // at most the largest client message cap
  std::deque<Outgoing> writes_;
  bool full_;
  bool welcomed_ = false;
  bool writing_ = false;
  bool closing_ = false;
  bool peerDone_ = false;
  bool closed_ = false;
  std::string peer_;                 // address:port, for the log
  std::string peerAddress_;          // for the failed-token limit
  uint32_t clientCapabilities_ = 0;  // from Hello: the stream modes the client can show
};

}  // namespace paprsek::net
