#pragma once
// What the probe measured: fps, camera-to-frame latency percentiles, bytes
// per frame (all, and by stream mode: JPEG frames and grid frames), the server's render and encode
// times, per frame and summed up, as text or JSON.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "probe/client.h"

namespace paprsek::probe {

struct FrameRecord {
  size_t index = 0;  // order of arrival
  proto::FrameInfo info;
  bool grid = false;  // a GridFrame
  uint64_t wireBytes = 0;
  uint64_t receivedUs = 0;
  std::optional<double> latencyMs;
  std::vector<proto::StatEntry> stats;
};

class Report {
 public:
  void add(const ReceivedFrame& frame);
  void setWelcome(const proto::Welcome& w) { welcome_ = w; }
  void setError(nlohmann::json error) { error_ = std::move(error); }
  void setElapsed(double seconds) { elapsed_ = seconds; }
  /// Scene-asset bytes received (grid mode textures).
  void setAssetBytes(uint64_t bytes) { assetBytes_ = bytes; }
  /// The connection was lost and made again.
  void addReconnect() { ++reconnects_; }

  size_t frames() const { return frames_.size(); }
  nlohmann::json toJson(bool withFrames) const;
  std::string toText() const;

 private:
  nlohmann::json summary() const;

  std::vector<FrameRecord> frames_;
  std::optional<proto::Welcome> welcome_;
  nlohmann::json error_;
  double elapsed_ = 0;
  uint64_t assetBytes_ = 0;
  int reconnects_ = 0;
};

/// Nearest-rank percentile (p in [0, 100]) of unsorted values; 0 if none.
double percentile(std::vector<double> values, double p);

}  // namespace paprsek::probe
