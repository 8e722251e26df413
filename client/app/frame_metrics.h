#pragma once
// Rates and latencies for the HUD, over a sliding second.

#include <cstdint>
#include <deque>
#include <optional>

#include "net/link_events.h"

namespace paprsek::client {

class FrameMetrics {
 public:
  void frameDrawn(uint64_t nowUs);
  void frameReceived(const ReceivedFrame& frame);
  /// A frame was shown; the first of each camera sequence gives a latency
  /// (camera message made to frame on screen), returned.
  std::optional<double> frameShown(const ReceivedFrame& frame, uint64_t nowUs);

  double clientFps(uint64_t nowUs);
  double serverFps(uint64_t nowUs);
  double bandwidthMBps(uint64_t nowUs);
  double bytesPerFrame() const { return bytesPerFrame_; }
  std::optional<double> latencyMs() const { return latencyMs_; }

 private:
  struct Arrival {
    uint64_t us, bytes;
  };
  static void trim(std::deque<uint64_t>& times, uint64_t nowUs);
  void trimArrivals(uint64_t nowUs);

  std::deque<uint64_t> draws_;
  std::deque<Arrival> arrivals_;
  double bytesPerFrame_ = 0;
  std::optional<double> latencyMs_;
  std::optional<uint32_t> lastTimedCamera_;
};

}  // namespace paprsek::client
