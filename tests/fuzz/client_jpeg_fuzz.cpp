// libFuzzer target: the client's side of a Frame message. The input is a
// Frame payload (frame header fields, then JPEG bytes), decoded as the
// client decodes frames: the codec validates the fields, then the guarded
// decoder checks the JPEG header against them, refuses anything but
// baseline, and stops at the first warning or past its scan limit. JPEGs
// with a restart marker after every row of MCUs (seed restarts24x136) are
// cut into bands decoded on two threads.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "decode/jpeg_decoder.h"
#include "protocol/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace paprsek;
  // A smaller cap than the client's keeps each run's buffer small.
  static client::JpegDecoder decoder(1024, 2);
  static std::vector<uint8_t> pixels;
  try {
    auto message = proto::decodeServerMessage(proto::MessageType::Frame, {data, size});
    const auto& frame = std::get<proto::Frame>(message);
    const int w = frame.info.width, h = frame.info.height;
    decoder.check(frame.jpeg, w, h);  // before the buffer is sized by the header's numbers
    pixels.resize(size_t(w) * size_t(h) * client::kDecodedPixelSize);
    decoder.decode(frame.jpeg, w, h, pixels, client::RowOrder::BottomUp);
  } catch (const proto::ProtocolError&) {
  } catch (const client::JpegRejected&) {
  }
  return 0;
}
