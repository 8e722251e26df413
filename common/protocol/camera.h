#pragma once
// The camera as it travels: eye, orientation (view direction and up, not
// necessarily unit length) and vertical field of view, all f32.

#include <array>
#include <optional>
#include <string>

#include "protocol/wire_reader.h"
#include "protocol/wire_writer.h"

namespace paprsek::proto {

using Vec3f = std::array<float, 3>;

struct WireCamera {
  Vec3f eye{0, 0, 5};
  Vec3f forward{0, 0, -1};
  Vec3f up{0, 1, 0};
  float fovY = 60;  // degrees, in (0, 180)

  bool operator==(const WireCamera&) const = default;
};

/// Why the camera cannot be used (non-finite values, fov outside (0, 180),
/// zero-length or parallel forward and up); nothing when it can.
std::optional<std::string> cameraError(const WireCamera& c);

inline constexpr size_t kWireCameraSize = 40;
void writeCamera(WireWriter& w, const WireCamera& c);
/// Reads and validates (InvalidValue naming what is wrong).
WireCamera readCamera(WireReader& r);

}  // namespace paprsek::proto
