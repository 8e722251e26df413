#pragma once
// Between the protocol's wire forms (common/) and the renderer's types.

#include <optional>
#include <string>

#include "protocol/camera.h"
#include "protocol/settings.h"
#include "render/core/camera.h"
#include "render/core/settings.h"
#include "render/scene/scene.h"

namespace paprsek::net {

/// The renderer's camera for a validated wire camera; nothing (with the
/// reason in `error`) if the renderer still refuses it.
std::optional<Camera> toCamera(const proto::WireCamera& c, std::string& error);

/// A scene's own camera as it is announced in Welcome.
proto::WireCamera toWireCamera(const CameraSpec& spec);

/// What the renderer is asked for: the session's settings, the scene's
/// depth where the client left it to the scene.
RenderSettings toRenderSettings(const proto::SessionSettings& s, const Scene& scene);

}  // namespace paprsek::net
