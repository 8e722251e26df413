#pragma once
// What every session of one server shares.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "net/auth_limiter.h"
#include "net/render_job.h"
#include "net/scene_catalog.h"
#include "net/scheduler.h"
#include "net/session_limits.h"
#include "net/session_registry.h"

namespace paprsek::net {

struct ServerContext {
  const SceneCatalog& catalog;
  Scheduler& scheduler;
  SessionRegistry& registry;
  std::optional<std::string> token;  // set: clients must prove they know it
  std::vector<uint8_t> welcome;      // the encoded Welcome, the same for all
  SessionLimits limits;
  AuthLimiter& authLimiter;
  Clock::time_point started = Clock::now();
};

}  // namespace paprsek::net
