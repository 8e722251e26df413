#include "app/frame_metrics.h"

namespace paprsek::client {
namespace {

constexpr uint64_t kWindowUs = 1'000'000;

}  // namespace

void FrameMetrics::trim(std::deque<uint64_t>& times, uint64_t nowUs) {
  while (!times.empty() && times.front() + kWindowUs < nowUs) times.pop_front();
}

void FrameMetrics::trimArrivals(uint64_t nowUs) {
  while (!arrivals_.empty() && arrivals_.front().us + kWindowUs < nowUs) arrivals_.pop_front();
}

void FrameMetrics::frameDrawn(uint64_t nowUs) {
  draws_.push_back(nowUs);
  trim(draws_, nowUs);
}

void FrameMetrics::frameReceived(const ReceivedFrame& frame) {
  arrivals_.push_back({frame.receivedUs, frame.wireBytes});
  trimArrivals(frame.receivedUs);
  // Smoothed, so the HUD figure stays readable.
  bytesPerFrame_ = bytesPerFrame_ == 0 ? double(frame.wireBytes)
                                       : 0.9 * bytesPerFrame_ + 0.1 * double(frame.wireBytes);
}

std::optional<double> FrameMetrics::frameShown(const ReceivedFrame& frame, uint64_t nowUs) {
  if (lastTimedCamera_ == frame.info.cameraSequence || frame.info.clientTimeUs == 0 ||
      nowUs < frame.info.clientTimeUs)
    return std::nullopt;
  lastTimedCamera_ = frame.info.cameraSequence;
  latencyMs_ = double(nowUs - frame.info.clientTimeUs) / 1e3;
  return latencyMs_;
}

double FrameMetrics::clientFps(uint64_t nowUs) {
  trim(draws_, nowUs);
  return double(draws_.size()) * 1e6 / double(kWindowUs);
}

double FrameMetrics::serverFps(uint64_t nowUs) {
  trimArrivals(nowUs);
  return double(arrivals_.size()) * 1e6 / double(kWindowUs);
}

double FrameMetrics::bandwidthMBps(uint64_t nowUs) {
  trimArrivals(nowUs);
  uint64_t bytes = 0;
  for (const Arrival& a : arrivals_) bytes += a.bytes;
  return double(bytes) / 1e6 * 1e6 / double(kWindowUs);
}

}  // namespace paprsek::client
