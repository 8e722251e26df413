#pragma once
// What the packet shader records for the adaptive grid's samples, lane by
// lane (render/subsample/sample_policies.h is the scalar twin): the ray
// tree's objects and lights, and the first hit's lighting split.

#include "grid/grid_frame.h"
#include "render/subsample/sample_path.h"
#include "render/subsample/texture_table.h"

namespace paprsek {

template <int N>
struct PacketRecord {
  SamplePath* paths[N] = {};  // null: the lane is not recorded
  grid::Sample* samples[N] = {};
  const TextureTable* textures = nullptr;
};

}  // namespace paprsek
