#pragma once
// The client's clock for latency: microseconds on a steady clock. Camera
// messages carry it and frames echo it back.

#include <chrono>
#include <cstdint>

namespace paprsek::client {

inline uint64_t clientNowUs() {
  using namespace std::chrono;
  return uint64_t(duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count());
}

}  // namespace paprsek::client
