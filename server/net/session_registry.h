#pragma once
// The sessions a server has open: walked at shutdown, and counted for
// --max-clients and the statistics. Thread-safe.
//
// A connection takes a slot at its Hello, not at accept, and gives it back
// as soon as it starts closing: a client that says Bye, or drops its
// socket, and at once connects again must find its old slot free. The
// connections without a slot (handshaking, refused, closing) are bounded
// apart (acceptsConnection()).

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace paprsek::net {

class Session;

class SessionRegistry {
 public:
  explicit SessionRegistry(int maxClients = 16) : maxClients_(maxClients) {}

  void add(const std::shared_ptr<Session>& s) {
    std::lock_guard lock(mutex_);
    sessions_.push_back({s, s.get(), false});
    open_.store(int(sessions_.size()));
  }
  /// Takes one of the --max-clients slots for `s`; false when all are taken.
  bool admit(const Session* s) {
    std::lock_guard lock(mutex_);
    if (admitted_.load() >= maxClients_) return false;
    for (auto& entry : sessions_)
      if (entry.key == s && !entry.admitted) {
        entry.admitted = true;
        admitted_.fetch_add(1);
        return true;
      }
    return false;
  }
  /// Gives `s`'s slot back, if it holds one: a closing session serves no
  /// more frames, so the next client need not wait for its socket to go.
  void release(const Session* s) {
    std::lock_guard lock(mutex_);
    for (auto& entry : sessions_)
      if (entry.key == s && entry.admitted) {
        entry.admitted = false;
        admitted_.fetch_sub(1);
      }
  }
  void remove(const Session* s) {
    std::lock_guard lock(mutex_);
    std::erase_if(sessions_, [&](const Entry& e) {
      bool gone = e.key == s || e.session.expired();
      if (gone && e.admitted) admitted_.fetch_sub(1);
      return gone;
    });
    open_.store(int(sessions_.size()));
  }
  std::vector<std::shared_ptr<Session>> all() const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<Session>> out;
    for (const auto& e : sessions_)
      if (auto p = e.session.lock()) out.push_back(std::move(p));
    return out;
  }
  /// Connections open, handshaking and closing ones included.
  const std::atomic<int>& open() const { return open_; }
  /// Sessions holding a slot: past their Hello and not closing.
  const std::atomic<int>& admitted() const { return admitted_; }
  /// Whether a new connection may even start its handshake: the ones not
  /// admitted (handshaking, or refused or closing) are held to as many
  /// again as the slots, and at least kMinUnadmitted, so a flood of
  /// half-open connections stays bounded while a client that just closed
  /// one (still lingering) can open the next.
  bool acceptsConnection() const {
    return open_.load() - admitted_.load() < std::max(maxClients_, kMinUnadmitted);
  }
  static constexpr int kMinUnadmitted = 8;

 private:
  struct Entry {
    std::weak_ptr<Session> session;
    const Session* key;
    bool admitted;
  };
  const int maxClients_;
  mutable std::mutex mutex_;
  std::vector<Entry> sessions_;
  std::atomic<int> open_{0}, admitted_{0};
};

}  // namespace paprsek::net
