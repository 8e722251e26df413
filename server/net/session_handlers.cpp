// What a session does with each message once the handshake is done. Each
// handler validates what the codec cannot (it needs the server's state)
// and updates the stream state; the scheduler does the rest.

#include <spdlog/spdlog.h>

#include "net/session.h"
#include "net/wire_convert.h"

namespace paprsek::net {
namespace {

using proto::ErrorCode;
using proto::MessageType;
using proto::ProtocolError;

[[noreturn]] void reject(ErrorCode code, MessageType type, const std::string& text) {
  throw ProtocolError(code, uint16_t(type), std::string(messageTypeName(type)) + ": " + text);
}

}  // namespace

void Session::handle(const proto::ClientMessage& message) {
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, proto::SetCamera>) {
          onCamera(m);
        } else if constexpr (std::is_same_v<M, proto::SetSettings>) {
          onSettings(m);
        } else if constexpr (std::is_same_v<M, proto::SelectScene>) {
          onScene(m);
        } else if constexpr (std::is_same_v<M, proto::FrameAck>) {
          onAck(m);
        } else if constexpr (std::is_same_v<M, proto::Ping>) {
          auto us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() -
                                                                          context_.started);
          send(proto::encode(proto::Pong{m.token, uint64_t(us.count())}));
        } else {
          reject(ErrorCode::UnexpectedMessage, typeOf(message), "handshake already done");
        }
      },
      message);
}

void Session::onCamera(const proto::SetCamera& m) {
  std::string error;
  auto camera = toCamera(m.camera, error);
  if (!camera) reject(ErrorCode::InvalidValue, MessageType::SetCamera, error);
  stream_.setCamera(m, *camera, Clock::now());
  context_.scheduler.notify();
}

void Session::onSettings(const proto::SetSettings& m) {
  proto::SessionSettings s = stream_.settings();
  std::optional<double> animationTime;
  for (const proto::SettingEntry& e : m.entries) {
    if (e.key == proto::SettingKey::AnimationTime)
      animationTime = std::get<double>(e.value);
    else
      proto::applySetting(s, e);
  }
  if (s.streamMode == proto::StreamMode::Grid && !(clientCapabilities_ & proto::kCapGrid))
    reject(ErrorCode::InvalidValue, MessageType::SetSettings,
           "stream_mode grid: the client's Hello did not offer the grid capability");
  const Scene& scene = *context_.catalog.at(stream_.sceneIndex()).scene;
  if (auto error = toRenderSettings(s, scene).validate())
    reject(ErrorCode::InvalidValue, MessageType::SetSettings, *error);
  stream_.setSettings(m.sequence, s, animationTime, Clock::now());
  context_.scheduler.notify();
}

void Session::onScene(const proto::SelectScene& m) {
  if (m.sceneIndex >= context_.catalog.size())
    reject(ErrorCode::InvalidValue, MessageType::SelectScene,
           "scene " + std::to_string(m.sceneIndex) + " out of range (" +
               std::to_string(context_.catalog.size()) + " scenes)");
  spdlog::debug("{}: scene {}", peer_, context_.catalog.at(m.sceneIndex).name);
  stream_.selectScene(m.sceneIndex, Clock::now());
  context_.scheduler.notify();
}

void Session::onAck(const proto::FrameAck& m) {
  if (!stream_.ack(m.frameNumber))
    reject(ErrorCode::InvalidValue, MessageType::FrameAck,
           "frame " + std::to_string(m.frameNumber) + " is not in flight");
  context_.scheduler.notify();
}

}  // namespace paprsek::net
