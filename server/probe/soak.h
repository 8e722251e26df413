#pragma once
// A soak run: many probe clients at once connect, stream, change camera
// and settings, and disconnect (politely or not) at random against one
// server for a fixed time, counting frames and errors and watching the
// server's resident memory.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "probe/client.h"

namespace paprsek::probe {

struct SoakOptions {
  ClientOptions client;
  int clients = 16;
  double seconds = 600;
  double warmUpSeconds = 30;  // memory growth is measured from here
  uint32_t seed = 1;
  std::optional<int> serverPid;  // for its resident memory (Linux /proc)
};

struct SoakReport {
  uint64_t frames = 0;
  uint64_t sessions = 0;
  uint64_t politeCloses = 0;  // Bye
  uint64_t abruptCloses = 0;  // socket closed without a word
  uint64_t settingsChanges = 0;
  uint64_t errors = 0;
  std::string firstError;
  long rssStartKiB = -1, rssWarmKiB = -1, rssEndKiB = -1;
  double seconds = 0;

  nlohmann::json toJson() const;
  std::string toText() const;
};

SoakReport runSoak(const SoakOptions& options);

/// VmRSS of a process in KiB, -1 when unreadable.
long residentKiB(int pid);

}  // namespace paprsek::probe
