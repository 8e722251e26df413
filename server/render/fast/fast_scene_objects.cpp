#include "render/fast/fast_scene.h"
#include "render/fast/fast_scene_impl.h"

namespace paprsek {

uint32_t FastScene::objectOf(int32_t prim) const { return impl_->primitive(prim).object; }

}  // namespace paprsek
