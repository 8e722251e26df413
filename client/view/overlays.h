#pragma once
// The help overlay (every key), the connection banner shown whenever the
// stream is not live, and the notices (refusals, rejected frames).

#include <chrono>
#include <deque>
#include <string>

#include "net/link_events.h"

namespace paprsek::client {

void drawHelp(bool* open);

/// Nothing while connected; else what is happening and why, centred.
void drawStatusBanner(const LinkStatus& status, const std::string& server);

struct Notice {
  std::string text;
  bool error = false;
  std::chrono::steady_clock::time_point shown = std::chrono::steady_clock::now();
};

/// The recent notices, newest last, at the bottom of the window.
void drawNotices(const std::deque<Notice>& notices);

}  // namespace paprsek::client
