#pragma once
// Our tracer's query modes: the fast tracer (FastScene) single-ray and in
// 8- and 16-lane packets, and the reference tracer (World, linear in the
// object count) as the baseline it is tested against.

#include "render/core/world.h"
#include "render/fast/fast_scene.h"
#include "tracer_mode.h"

namespace paprsek::bench {

std::unique_ptr<TracerMode> makeFastSingle(const FastScene& scene, std::string name = "ours x1");
/// lanes: 8 or 16.
std::unique_ptr<TracerMode> makeFastPacket(const FastScene& scene, int lanes,
                                           std::string name = "");
std::unique_ptr<TracerMode> makeReference(const World& world);

}  // namespace paprsek::bench
