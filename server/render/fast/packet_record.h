#pragma once
// What the packet shader records for the adaptive grid's samples, lane by
// lane (render/subsample/sample_policies.h is the scalar twin): the ray
// tree's objects and lights, and the first hit's lighting split. And the
// path a uniform cell's pixels are pinned to (the exact fill).

#include "grid/grid_frame.h"
#include "render/simd/lanes.h"
#include "render/subsample/sample_path.h"
#include "render/subsample/texture_table.h"

namespace paprsek {

template <int N>
struct PacketRecord {
  SamplePath* paths[N] = {};  // null: the lane is not recorded
  grid::Sample* samples[N] = {};
  const TextureTable* textures = nullptr;
  Vec3 forward{};  // the camera's axis: a textured sample's depth is along it
};

/// Exact fill (thesis 3.2.1), the twin of PinnedPolicy: the lanes are
/// pixels of one uniform cell. Each node of their ray tree must hit the
/// object the cell's corners saw there, and is lit by the lights that
/// reached the corners (no shadow rays). A lane whose rays leave that path
/// (another object hit, a bounce the others do not take, a longer or
/// shorter tree) is marked strayed, to be traced fully.
template <int N>
struct PacketPin {
  const SamplePath* path = nullptr;
  // Per path node, the lights whose visibility the path tells (null: all);
  // the others get shadow rays. So a cell whose corners saw the same
  // objects but not the same lights (a shadow edge) is pinned too.
  const uint32_t* known = nullptr;
  vmask<N> lanes{false};    // the cell's lanes
  vmask<N> strayed{false};  // lanes whose rays left the path
  int next = 0;             // the path node the next traced packet meets

  /// The lanes that followed the whole path.
  vmask<N> followed() const {
    return next == path->count ? vmask<N>(lanes && !strayed) : vmask<N>(false);
  }
};

}  // namespace paprsek
