#pragma once
// Helpers shared by the integration tests: clients of a test server, and
// waiting for the frame a change must produce.

#include <functional>
#include <optional>
#include <vector>

#include "probe/client.h"
#include "probe/jpeg_decode.h"
#include "process.h"
#include "protocol/stats.h"

namespace paprsek::test {

using probe::ProbeClient;
using probe::ReceivedFrame;

probe::ClientOptions clientOptions(const ServerProcess& server);

/// Small, paused at time 0, no refinement: one draft per change, quick.
std::vector<proto::SettingEntry> quietSettings(int width = 160, int height = 120);

/// The scene's own camera, from Welcome.
proto::WireCamera sceneCamera(const ProbeClient& client, size_t scene);
/// A camera `dx` to the side of the scene's.
proto::WireCamera shiftedCamera(const ProbeClient& client, size_t scene, float dx);

/// Frames until one satisfies `want`; nothing (and a test failure) when
/// none does in time.
std::optional<ReceivedFrame> frameWhere(ProbeClient& client,
                                        const std::function<bool(const ReceivedFrame&)>& want,
                                        Millis timeout = Millis(10000));
/// The first frame rendered with settings `sequence` (and the newest camera).
std::optional<ReceivedFrame> frameForSettings(ProbeClient& client, uint32_t sequence);
std::optional<ReceivedFrame> frameForCamera(ProbeClient& client, uint32_t sequence);

int64_t statInt(const ReceivedFrame& f, proto::StatKey key);
Image8 decode(const ReceivedFrame& f);
/// Peak signal-to-noise ratio in dB over RGB (infinity when identical).
double psnr(const Image8& a, const Image8& b);

/// Expects the next message to be an Error, then the server to close.
std::optional<proto::Error> errorThenClose(probe::Connection& c, Millis timeout = Millis(5000));

}  // namespace paprsek::test
