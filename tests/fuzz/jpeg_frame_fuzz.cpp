// libFuzzer target: the probe's side of a Frame message. The input is a
// Frame payload (frame header fields, then JPEG bytes); it is decoded as
// the probe decodes frames: the codec validates the fields, the guarded
// TurboJPEG decode checks size and baseline and stops on any warning.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "probe/jpeg_decode.h"
#include "protocol/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace paprsek;
  try {
    auto message = proto::decodeServerMessage(proto::MessageType::Frame, {data, size});
    const auto& frame = std::get<proto::Frame>(message);
    probe::decodeFrameJpeg(frame.jpeg, frame.info.width, frame.info.height);
  } catch (const proto::ProtocolError&) {
  } catch (const std::runtime_error&) {  // what decodeFrameJpeg throws on bad JPEG
  }
  return 0;
}
