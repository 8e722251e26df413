#pragma once
// --record and --replay: frames as received, stored as the Frame messages
// that carried them (the wire format, header included, one after another),
// so a replay goes through the same checks as a live connection.

#include <filesystem>
#include <fstream>
#include <vector>

#include "net/link_events.h"

namespace paprsek::client {

class FrameRecorder {
 public:
  /// Throws std::runtime_error naming the file when it cannot be created.
  explicit FrameRecorder(const std::filesystem::path& path);
  void write(const ReceivedFrame& frame);
  size_t frames() const { return frames_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  size_t frames_ = 0;
};

/// Every frame of a recording; throws std::runtime_error naming the file and
/// what was wrong (a bad message, a message other than Frame, a cut-off end).
std::vector<ReceivedFrame> readRecording(const std::filesystem::path& path);

}  // namespace paprsek::client
