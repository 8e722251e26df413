#pragma once
// What a still camera gets instead of idling (docs/PROTOCOL.md,
// "Refinement"): after the delay, a full-quality frame, then an
// anti-aliased one, then nothing until something changes.

#include <algorithm>

#include "protocol/messages.h"
#include "render/core/settings.h"

namespace paprsek::net {

/// Refinements are sent at no lower JPEG quality than this.
inline constexpr int kRefinedJpegQuality = 95;

inline proto::FrameKind nextRefinement(proto::FrameKind delivered) {
  return delivered == proto::FrameKind::Draft ? proto::FrameKind::Refined
                                              : proto::FrameKind::AntiAliased;
}

/// The render settings of a frame of `kind` for a session whose drafts use
/// `draft`: refinements are exact (no adaptive subsampling, full pixel
/// size), the anti-aliased one also supersampled.
inline RenderSettings refinedSettings(RenderSettings draft, proto::FrameKind kind) {
  if (kind == proto::FrameKind::Draft) return draft;
  draft.subsample.enabled = false;
  draft.scale = 1;
  if (kind == proto::FrameKind::AntiAliased)
    draft.samplesPerAxis = std::max(2, draft.samplesPerAxis);
  return draft;
}

inline int refinedJpegQuality(int draftQuality, proto::FrameKind kind) {
  return kind == proto::FrameKind::Draft ? draftQuality
                                         : std::max(draftQuality, kRefinedJpegQuality);
}

}  // namespace paprsek::net
