// Client-to-server messages: encoding and validating decoding.

#include <algorithm>

#include "protocol/codec.h"
#include "protocol/message_builder.h"
#include "protocol/wire_reader.h"

namespace paprsek::proto {
namespace {

Hello readHello(WireReader& r) {
  Hello m;
  m.version = r.u16();
  // Only the version is fixed across protocol versions: the server answers
  // a different one with VersionMismatch without reading further.
  if (m.version != kProtocolVersion) return m;
  m.capabilities = r.u32();
  m.clientName = r.string("client name", kMaxNameLength);
  r.expectEnd();
  return m;
}

AuthResponse readAuthResponse(WireReader& r) {
  AuthResponse m;
  auto b = r.bytes(kProofSize);
  std::copy(b.begin(), b.end(), m.proof.begin());
  r.expectEnd();
  return m;
}

SetCamera readSetCamera(WireReader& r) {
  SetCamera m;
  m.sequence = r.u32();
  m.clientTimeUs = r.u64();
  m.camera = readCamera(r);
  r.expectEnd();
  return m;
}

SetSettings readSetSettings(WireReader& r) {
  SetSettings m;
  m.sequence = r.u32();
  uint16_t count = r.u16();
  if (count > kMaxSettingsPerMessage)
    r.fail(ErrorCode::Malformed, std::to_string(count) + " entries over the limit of " +
                                     std::to_string(kMaxSettingsPerMessage));
  m.entries.reserve(count);
  for (uint16_t i = 0; i < count; ++i) {
    SettingEntry e = readSettingEntry(r);
    bool repeated = std::any_of(m.entries.begin(), m.entries.end(),
                                [&](const SettingEntry& o) { return o.key == e.key; });
    if (repeated)
      r.fail(ErrorCode::InvalidValue,
             std::string(findSetting(uint16_t(e.key))->name) + " given more than once");
    m.entries.push_back(e);
  }
  r.expectEnd();
  return m;
}

template <class M, class Read>
M readSimple(WireReader& r, Read read) {
  M m = read(r);
  r.expectEnd();
  return m;
}

}  // namespace

std::vector<uint8_t> encode(const Hello& m) {
  return buildMessage(MessageType::Hello, [&](WireWriter& w) {
    w.u16(m.version);
    w.u32(m.capabilities);
    w.string(m.clientName.substr(0, kMaxNameLength));
  });
}

std::vector<uint8_t> encode(const AuthResponse& m) {
  return buildMessage(MessageType::AuthResponse, [&](WireWriter& w) { w.bytes(m.proof); });
}

std::vector<uint8_t> encode(const SetCamera& m) {
  return buildMessage(MessageType::SetCamera, [&](WireWriter& w) {
    w.u32(m.sequence);
    w.u64(m.clientTimeUs);
    writeCamera(w, m.camera);
  });
}

std::vector<uint8_t> encode(const SetSettings& m) {
  return buildMessage(MessageType::SetSettings, [&](WireWriter& w) {
    w.u32(m.sequence);
    w.u16(uint16_t(m.entries.size()));
    for (const SettingEntry& e : m.entries) writeSettingEntry(w, e);
  });
}

std::vector<uint8_t> encode(const SelectScene& m) {
  return buildMessage(MessageType::SelectScene, [&](WireWriter& w) { w.u16(m.sceneIndex); });
}

std::vector<uint8_t> encode(const FrameAck& m) {
  return buildMessage(MessageType::FrameAck, [&](WireWriter& w) { w.u32(m.frameNumber); });
}

std::vector<uint8_t> encode(const Ping& m) {
  return buildMessage(MessageType::Ping, [&](WireWriter& w) { w.u64(m.token); });
}

std::vector<uint8_t> encode(const Bye&) {
  return buildMessage(MessageType::Bye, [](WireWriter&) {});
}

std::vector<uint8_t> encode(const ClientMessage& m) {
  return std::visit([](const auto& v) { return encode(v); }, m);
}

MessageType typeOf(const ClientMessage& m) {
  static constexpr MessageType kTypes[] = {MessageType::Hello,       MessageType::AuthResponse,
                                           MessageType::SetCamera,   MessageType::SetSettings,
                                           MessageType::SelectScene, MessageType::FrameAck,
                                           MessageType::Ping,        MessageType::Bye};
  return kTypes[m.index()];
}

ClientMessage decodeClientMessage(MessageType type, std::span<const uint8_t> payload) {
  WireReader r(type, payload);
  switch (type) {
    case MessageType::Hello:
      return readHello(r);
    case MessageType::AuthResponse:
      return readAuthResponse(r);
    case MessageType::SetCamera:
      return readSetCamera(r);
    case MessageType::SetSettings:
      return readSetSettings(r);
    case MessageType::SelectScene:
      return readSimple<SelectScene>(r, [](WireReader& x) { return SelectScene{x.u16()}; });
    case MessageType::FrameAck:
      return readSimple<FrameAck>(r, [](WireReader& x) { return FrameAck{x.u32()}; });
    case MessageType::Ping:
      return readSimple<Ping>(r, [](WireReader& x) { return Ping{x.u64()}; });
    case MessageType::Bye:
      return readSimple<Bye>(r, [](WireReader&) { return Bye{}; });
    default:
      break;
  }
  r.fail(ErrorCode::UnknownType, "not a client-to-server message");
}

}  // namespace paprsek::proto
