#include "protocol/asset_assembler.h"

#include <string>
#include <utility>

#include "protocol/error.h"
#include "protocol/message_type.h"

namespace paprsek::proto {
namespace {

[[noreturn]] void outOfSequence(MessageType type, const std::string& text) {
  throw ProtocolError(ErrorCode::UnexpectedMessage, uint16_t(type),
                      std::string(messageTypeName(type)) + ": " + text);
}

}  // namespace

std::string AssetAssembler::pending() const {
  return "texture " + std::to_string(current_->textureId) + " of scene " +
         std::to_string(current_->sceneIndex) + " has " +
         std::to_string(current_->chunkCount - chunks_) + " chunks to come";
}

void AssetAssembler::begin(const SceneAsset& asset) {
  if (current_) outOfSequence(MessageType::SceneAsset, pending());
  current_ = asset;
  bytes_.clear();
  chunks_ = 0;
}

std::optional<AssembledAsset> AssetAssembler::add(const SceneAssetChunk& c) {
  constexpr MessageType kType = MessageType::SceneAssetChunk;
  if (!current_) outOfSequence(kType, "no SceneAsset before it");
  const SceneAsset& a = *current_;
  const std::string which =
      "texture " + std::to_string(c.textureId) + " of scene " + std::to_string(c.sceneIndex);
  if (c.sceneIndex != a.sceneIndex || c.textureId != a.textureId)
    outOfSequence(kType, which + " while " + pending());
  if (c.offset != bytes_.size())
    outOfSequence(kType, which + ": offset " + std::to_string(c.offset) + ", expected " +
                             std::to_string(bytes_.size()));
  if (uint64_t(c.offset) + c.bytes.size() > a.byteSize)
    outOfSequence(kType, which + ": bytes past the announced " + std::to_string(a.byteSize));
  bytes_.insert(bytes_.end(), c.bytes.begin(), c.bytes.end());
  const bool lastChunk = ++chunks_ == a.chunkCount, allBytes = bytes_.size() == a.byteSize;
  if (lastChunk != allBytes)
    outOfSequence(kType, which + ": " + std::to_string(chunks_) + " of " +
                             std::to_string(a.chunkCount) + " chunks hold " +
                             std::to_string(bytes_.size()) + " of " + std::to_string(a.byteSize) +
                             " bytes");
  if (!lastChunk) return std::nullopt;
  AssembledAsset done{a.sceneIndex, a.textureId, a.textureCount, std::move(bytes_)};
  current_.reset();
  bytes_ = {};
  return done;
}

void AssetAssembler::interruptedBy(MessageType type) const {
  if (current_) outOfSequence(type, "arrived while " + pending());
}

}  // namespace paprsek::proto
