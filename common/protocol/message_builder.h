#pragma once
// Builds one message: header, payload written by a callback, length patched
// in and checked against the type's cap.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocol/header.h"
#include "protocol/wire_writer.h"

namespace paprsek::proto {

template <class WritePayload>
std::vector<uint8_t> buildMessage(MessageType type, WritePayload&& writePayload,
                                  size_t reserve = 64) {
  std::vector<uint8_t> out;
  out.reserve(kHeaderSize + reserve);
  appendHeader(out, type, 0);
  WireWriter w(out);
  writePayload(w);
  uint64_t length = uint64_t(out.size()) - kHeaderSize;
  if (length > messageTypeInfo(type).maxPayload)
    throw std::length_error(std::string(messageTypeName(type)) + ": payload of " +
                            std::to_string(length) + " bytes over the type's cap");
  w.patchU32(8, uint32_t(length));
  return out;
}

}  // namespace paprsek::proto
