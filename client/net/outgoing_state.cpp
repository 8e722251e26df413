#include "net/outgoing_state.h"

#include "protocol/codec.h"

namespace paprsek::client {
namespace {

/// Animation time is an action (set the clock once), not state to restore.
bool isState(uint16_t key) { return key != uint16_t(proto::SettingKey::AnimationTime); }

}  // namespace

uint32_t OutgoingState::setCamera(const proto::WireCamera& camera, uint64_t clientTimeUs) {
  std::lock_guard lock(mutex_);
  camera_ = proto::SetCamera{++cameraSequence_, clientTimeUs, camera};
  cameraDue_ = true;
  return cameraSequence_;
}

uint32_t OutgoingState::changeSettings(std::vector<proto::SettingEntry> entries) {
  std::lock_guard lock(mutex_);
  unconfirmed_.push_back(proto::SetSettings{++settingsSequence_, std::move(entries)});
  ++settingsDue_;
  return settingsSequence_;
}

void OutgoingState::selectScene(uint16_t index) {
  std::lock_guard lock(mutex_);
  scene_ = index;
  sceneDue_ = true;
}

void OutgoingState::ack(uint32_t connection, uint32_t frameNumber) {
  std::lock_guard lock(mutex_);
  acks_.emplace_back(connection, frameNumber);
}

uint32_t OutgoingState::cameraSequence() const {
  std::lock_guard lock(mutex_);
  return cameraSequence_;
}

uint32_t OutgoingState::settingsSequence() const {
  std::lock_guard lock(mutex_);
  return settingsSequence_;
}

std::optional<uint16_t> OutgoingState::scene() const {
  std::lock_guard lock(mutex_);
  return scene_;
}

std::vector<std::vector<uint8_t>> OutgoingState::takeDue(uint32_t connection) {
  std::lock_guard lock(mutex_);
  std::vector<std::vector<uint8_t>> out;
  // Settings and scene before the camera, so the first frame uses them.
  if (resendConfirmed_ && settingsSequence_ > 0 && (!confirmed_.empty() || unconfirmed_.empty())) {
    // Numbered just below the unconfirmed changes that follow it, so the
    // sequence frames echo keeps increasing.
    uint32_t sequence =
        unconfirmed_.empty() ? settingsSequence_ : unconfirmed_.front().sequence - 1;
    proto::SetSettings all{sequence, {}};
    for (const auto& [key, value] : confirmed_)
      all.entries.push_back({proto::SettingKey(key), value});
    out.push_back(proto::encode(all));
  }
  resendConfirmed_ = false;
  for (size_t i = unconfirmed_.size() - settingsDue_; i < unconfirmed_.size(); ++i)
    out.push_back(proto::encode(unconfirmed_[i]));
  settingsDue_ = 0;
  if (sceneDue_ && scene_) out.push_back(proto::encode(proto::SelectScene{*scene_}));
  sceneDue_ = false;
  if (cameraDue_ && camera_) out.push_back(proto::encode(*camera_));
  cameraDue_ = false;
  for (auto [from, frame] : acks_)
    if (from == connection) out.push_back(proto::encode(proto::FrameAck{frame}));
  acks_.clear();
  return out;
}

void OutgoingState::resendAll() {
  std::lock_guard lock(mutex_);
  resendConfirmed_ = true;
  settingsDue_ = unconfirmed_.size();
  sceneDue_ = scene_.has_value();
  cameraDue_ = camera_.has_value();
  acks_.clear();
}

void OutgoingState::confirmSettings(uint32_t sequence) {
  std::lock_guard lock(mutex_);
  while (!unconfirmed_.empty() && unconfirmed_.front().sequence <= sequence) {
    if (settingsDue_ == unconfirmed_.size()) break;  // not even sent yet
    for (const proto::SettingEntry& e : unconfirmed_.front().entries)
      if (isState(uint16_t(e.key))) confirmed_[uint16_t(e.key)] = e.value;
    unconfirmed_.pop_front();
  }
}

std::vector<proto::SettingEntry> OutgoingState::rollBackUnconfirmed() {
  std::lock_guard lock(mutex_);
  std::vector<proto::SettingEntry> undone;
  for (const proto::SetSettings& s : unconfirmed_)
    undone.insert(undone.end(), s.entries.begin(), s.entries.end());
  unconfirmed_.clear();
  settingsDue_ = 0;
  return undone;
}

}  // namespace paprsek::client
