#include "net/recording.h"

#include <algorithm>
#include <stdexcept>

#include "decode/grid_decoder.h"
#include "net/message_stream.h"
#include "protocol/asset_assembler.h"
#include "protocol/codec.h"

namespace paprsek::client {
namespace {

/// Adds one message of a recording to what was read so far.
class RecordingReader {
 public:
  void take(WireMessage& m) {
    const proto::MessageType type = proto::typeOf(m.message);
    if (type != proto::MessageType::SceneAssetChunk) assets_.interruptedBy(type);
    if (auto* frame = std::get_if<proto::Frame>(&m.message)) {
      read_.frames.push_back(
          {frame->info, proto::StreamMode::Jpeg, std::move(frame->jpeg), m.wireBytes, 0, 0});
    } else if (auto* gridFrame = std::get_if<proto::GridFrame>(&m.message)) {
      read_.frames.push_back({gridFrame->info, proto::StreamMode::Grid, std::move(gridFrame->grid),
                              m.wireBytes, 0, 0});
    } else if (auto* asset = std::get_if<proto::SceneAsset>(&m.message)) {
      assets_.begin(*asset);
    } else if (auto* chunk = std::get_if<proto::SceneAssetChunk>(&m.message)) {
      if (auto done = assets_.add(*chunk))
        read_.textures.push_back(decodeTexture(std::move(*done)));
    } else {
      throw std::runtime_error(std::string("a ") + proto::messageTypeName(type) +
                               " message, not a frame or a scene asset");
    }
  }
  bool assembling() const { return assets_.assembling(); }
  Recording done() { return std::move(read_); }

 private:
  proto::AssetAssembler assets_;
  Recording read_;
};

}  // namespace

FrameRecorder::FrameRecorder(const std::filesystem::path& path)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("--record: cannot create " + path.string());
}

void FrameRecorder::put(const std::vector<uint8_t>& bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out_.flush();
  if (!out_) throw std::runtime_error("--record: cannot write " + path_.string());
}

void FrameRecorder::write(const ReceivedFrame& frame) {
  put(frame.mode == proto::StreamMode::Grid ? proto::encodeGridFrame(frame.info, frame.payload)
                                            : proto::encodeFrame(frame.info, frame.payload));
  ++frames_;
}

void FrameRecorder::write(const event::TextureArrived& t) {
  const std::vector<uint8_t>& bytes = *t.coded;
  const uint32_t size = uint32_t(bytes.size());
  const uint32_t chunks = (size + proto::kMaxAssetChunkData - 1) / proto::kMaxAssetChunkData;
  put(proto::encode(proto::SceneAsset{t.sceneIndex, t.textureId, t.textureCount, size, chunks}));
  for (uint32_t at = 0; at < size; at += proto::kMaxAssetChunkData) {
    const uint32_t n = std::min(proto::kMaxAssetChunkData, size - at);
    put(proto::encodeSceneAssetChunk(t.sceneIndex, t.textureId, at,
                                     std::span<const uint8_t>(bytes.data() + at, n)));
  }
}

struct RecordingParser::State {
  MessageStream stream;
  RecordingReader reader;
  uint64_t offset = 0;  // of the next message
};

RecordingParser::RecordingParser() : state_(std::make_unique<State>()) {}
RecordingParser::~RecordingParser() = default;

void RecordingParser::append(std::span<const uint8_t> bytes) {
  State& s = *state_;
  s.stream.append(bytes);
  try {
    while (auto m = s.stream.next()) {
      s.reader.take(*m);
      s.offset += m->wireBytes;
    }
  } catch (const std::runtime_error& e) {  // ProtocolError among them
    throw std::runtime_error(std::string(e.what()) + " (message at byte " +
                             std::to_string(s.offset) + ")");
  }
}

Recording RecordingParser::finish() {
  State& s = *state_;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(what + " (message at byte " + std::to_string(s.offset) + ")");
  };
  if (s.stream.buffered() > 0) fail("the file ends inside a message");
  if (s.reader.assembling()) fail("the file ends inside a scene asset");
  Recording r = s.reader.done();
  if (r.frames.empty()) fail("no frames");
  return r;
}

Recording readRecording(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("--replay: cannot open " + path.string());
  RecordingParser parser;
  std::vector<uint8_t> chunk(1 << 20);
  try {
    while (in) {
      in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(chunk.size()));
      parser.append(std::span<const uint8_t>(chunk.data(), size_t(in.gcount())));
    }
    return parser.finish();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("--replay: " + path.string() + ": " + e.what());
  }
}

}  // namespace paprsek::client
