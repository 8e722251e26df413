// paprsek-grid-decode: how long a grid frame takes to decode, on one thread
// and on two (grid::ThreadPair), in turns over the same coded frame, e.g.
//   paprsek-render scenes/textured.json --size 1280x720 --grid 80x60
//       --save-grid g --output g.png
//   paprsek-grid-decode g/grid.bin
// A program to run by hand, not a test: the figures depend on the machine.

#include <malloc.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "grid/grid_codec.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Times {
  std::vector<double> ms;
  double at(double q) {
    std::sort(ms.begin(), ms.end());
    return ms[std::min(ms.size() - 1, size_t(q * double(ms.size())))];
  }
};

double decodeMs(const std::vector<uint8_t>& bytes, paprsek::grid::ParallelPair& pair,
                paprsek::grid::GridFrame& out) {
  const auto start = Clock::now();
  out = paprsek::grid::decodeGrid(bytes, pair);
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int usage(const char* why) {
  std::fprintf(stderr, "paprsek-grid-decode: %s\nusage: paprsek-grid-decode GRID_FILE [RUNS]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) return usage("one grid file expected, then optionally a run count");
  // Freed memory kept, as in the client's heap, which has held frames for
  // a while (its replay's decode time does not change with these): else
  // each decode's fresh pages dominate the figure, differently per thread.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) return usage((std::string("cannot read ") + argv[1]).c_str());
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  char* end = nullptr;
  const long runs = argc == 3 ? std::strtol(argv[2], &end, 10) : 400;
  if (argc == 3 && (*end != '\0' || runs < 1 || runs > 100000))
    return usage("the run count must be a whole number from 1 to 100000");
  paprsek::grid::SerialPair serial;
  paprsek::grid::ThreadPair threads;
  Times one, two;
  paprsek::grid::GridFrame a, b;
  try {
    for (long i = 0; i < runs; ++i) {
      one.ms.push_back(decodeMs(bytes, serial, a));
      two.ms.push_back(decodeMs(bytes, threads, b));
    }
  } catch (const paprsek::grid::GridCodecError& e) {
    std::fprintf(stderr, "paprsek-grid-decode: %s: %s\n", argv[1], e.what());
    return 1;
  }
  if (!(a == b)) {
    std::fprintf(stderr, "paprsek-grid-decode: one and two threads decoded different grids\n");
    return 1;
  }
  std::printf("%s: %zu bytes, %dx%d, %zu samples, %zu cells, %zu traced pixel bytes\n", argv[1],
              bytes.size(), a.width, a.height, a.samples.size(), a.cells.size(),
              a.tracedPixels.size());
  std::printf("decode ms over %ld runs each, in turns   p10     p50     p90\n", runs);
  std::printf("one thread                              %.3f   %.3f   %.3f\n", one.at(0.1),
              one.at(0.5), one.at(0.9));
  std::printf("two threads                             %.3f   %.3f   %.3f\n", two.at(0.1),
              two.at(0.5), two.at(0.9));
  return 0;
}
