#pragma once
// --record and --replay: frames as received, stored as the messages that
// carried them (the wire format, header included, one after another):
// Frame and GridFrame messages, and grid mode's textures as SceneAsset and
// SceneAssetChunk messages, so a replay goes through the same checks as a
// live connection.

#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <vector>

#include "net/link_events.h"

namespace paprsek::client {

class FrameRecorder {
 public:
  /// Throws std::runtime_error naming the file when it cannot be created.
  explicit FrameRecorder(const std::filesystem::path& path);
  void write(const ReceivedFrame& frame);
  /// A texture, as the asset messages that brought it.
  void write(const event::TextureArrived& texture);
  size_t frames() const { return frames_; }

 private:
  void put(const std::vector<uint8_t>& message);

  std::filesystem::path path_;
  std::ofstream out_;
  size_t frames_ = 0;
};

struct Recording {
  std::vector<ReceivedFrame> frames;            // as received: the view decodes them
  std::vector<event::TextureArrived> textures;  // in the order recorded
};

/// A recording's bytes as they are read: each message checked as a live
/// connection checks it, textures assembled and decoded (grid frames are
/// decoded by their view, whose cost a replay measures).
class RecordingParser {
 public:
  RecordingParser();
  ~RecordingParser();
  /// Throws std::runtime_error naming what was wrong and the message's
  /// offset: a bad message, a message of another type, a bad texture.
  void append(std::span<const uint8_t> bytes);
  /// What was read; throws std::runtime_error when the bytes end inside a
  /// message or an asset, or hold no frame.
  Recording finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Every frame and texture of a recording; throws std::runtime_error naming
/// the file and what was wrong (see RecordingParser).
Recording readRecording(const std::filesystem::path& path);

}  // namespace paprsek::client
