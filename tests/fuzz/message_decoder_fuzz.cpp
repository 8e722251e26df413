// libFuzzer target: the server's message decoder. The input is a byte
// stream as a client would send it; every header is checked and every
// payload decoded exactly as a session does. Only ProtocolError may leave
// the codec; anything else (or a sanitizer report) is a bug.

#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace paprsek::proto;
  std::span<const uint8_t> input(data, size);
  try {
    while (input.size() >= kHeaderSize) {
      Header header = parseHeader(input.first<kHeaderSize>());
      const MessageTypeInfo& info = checkHeader(header, Direction::ClientToServer);
      input = input.subspan(kHeaderSize);
      if (header.length > input.size()) break;  // truncated: a session waits for more
      ClientMessage message = decodeClientMessage(info.type, input.first(header.length));
      input = input.subspan(header.length);
      // What decodes must encode back to a message the decoder accepts.
      std::vector<uint8_t> again = encode(message);
      decodeClientMessage(info.type, std::span<const uint8_t>(again).subspan(kHeaderSize));
    }
  } catch (const ProtocolError&) {
  }
  return 0;
}
