// libFuzzer target: the JSON scene loader (parseScene from a buffer).
// Bad scenes must fail with SceneError naming the field; nothing else may
// escape. Asset paths resolve under a folder that does not exist, so the
// loader never reads this machine's files.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "render/scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view json(reinterpret_cast<const char*>(data), size);
  try {
    paprsek::parseScene(json, "fuzz.json", "/nonexistent-paprsek-fuzz");
  } catch (const paprsek::SceneError&) {
  }
  return 0;
}
