// paprsek-client: the OpenGL thin client of a paprsek-server.

#include <malloc.h>

#include <iostream>

#include "app/client_app.h"
#include "app/options.h"
#include "app/replay.h"
#include "app/stop_signal.h"

namespace {

/// Every frame decodes into buffers of about a megabyte, which glibc maps
/// fresh from the kernel and unmaps when freed (and trims off its heap
/// when they came from there): each page of each frame a page fault. Kept
/// for reuse instead: a fraction of a millisecond every frame.
void keepFreedMemoryForReuse() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace paprsek::client;
  keepFreedMemoryForReuse();
  auto parsed = parseOptions(argc, argv);
  if (auto* code = std::get_if<int>(&parsed)) return *code;
  const ClientOptions& options = std::get<ClientOptions>(parsed);
  installStopSignals();
  try {
    if (options.replay) return runReplay(options);
    ClientApp app(options);
    return app.run();
  } catch (const std::exception& e) {
    std::cerr << "paprsek-client: " << e.what() << "\n";
    return 1;
  }
}
