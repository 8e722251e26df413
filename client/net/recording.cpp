#include "net/recording.h"

#include <stdexcept>

#include "net/message_stream.h"
#include "protocol/codec.h"

namespace paprsek::client {

FrameRecorder::FrameRecorder(const std::filesystem::path& path)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("--record: cannot create " + path.string());
}

void FrameRecorder::write(const ReceivedFrame& frame) {
  std::vector<uint8_t> bytes = proto::encodeFrame(frame.info, frame.payload);
  out_.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out_.flush();
  if (!out_) throw std::runtime_error("--record: cannot write " + path_.string());
  ++frames_;
}

std::vector<ReceivedFrame> readRecording(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("--replay: cannot open " + path.string());
  MessageStream stream;
  std::vector<ReceivedFrame> frames;
  std::vector<uint8_t> chunk(1 << 20);
  uint64_t offset = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("--replay: " + path.string() + ": " + what + " (message at byte " +
                             std::to_string(offset) + ")");
  };
  while (in) {
    in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(chunk.size()));
    stream.append(std::span<const uint8_t>(chunk.data(), size_t(in.gcount())));
    try {
      while (auto m = stream.next()) {
        auto* frame = std::get_if<proto::Frame>(&m->message);
        if (!frame)
          fail(std::string("a ") + proto::messageTypeName(proto::typeOf(m->message)) +
               " message, not a Frame");
        frames.push_back(
            {frame->info, proto::StreamMode::Jpeg, std::move(frame->jpeg), m->wireBytes, 0, 0});
        offset += m->wireBytes;
      }
    } catch (const proto::ProtocolError& e) {
      fail(e.what());
    }
  }
  if (stream.buffered() > 0) fail("the file ends inside a message");
  if (frames.empty()) fail("no frames");
  return frames;
}

}  // namespace paprsek::client
