#pragma once

#include <atomic>

namespace paprsek {

/// Set by whoever no longer wants a frame (the server, when a newer camera
/// arrives); the renderer checks it between tiles and returns early.
class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  void reset() { cancelled_.store(false, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace paprsek
