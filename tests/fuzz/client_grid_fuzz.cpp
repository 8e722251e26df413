// libFuzzer target: the client's grid mode input. The input is a stream of
// server messages as a connection (or a recording) delivers them: every
// header and payload is checked, scene assets are assembled from their
// chunks and decoded, grid frames are decoded and validated, and each grid
// that decodes is turned into the cells the GPU would draw.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "decode/grid_decoder.h"
#include "net/recording.h"
#include "view/grid_draw_list.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace paprsek::client;
  static GridDrawList list;
  static GridDecoder decoder;
  // Texture 1 a checker, so that cells of both kinds are made.
  static const paprsek::grid::CheckerPattern checker{{1, 1, 1}, {0, 0, 0}, 2};
  static const paprsek::grid::CheckerPattern* const kCheckers[] = {nullptr, &checker};
  Recording recording;
  try {
    RecordingParser parser;
    parser.append({data, size});
    recording = parser.finish();
  } catch (const std::runtime_error&) {  // what the client reports, and goes on
    return 0;
  }
  for (ReceivedFrame& frame : recording.frames) {
    if (frame.mode != paprsek::proto::StreamMode::Grid) continue;
    decoder.decode(frame);
    if (frame.grid) buildDrawList(*frame.grid, kCheckers, list);
  }
  return 0;
}
