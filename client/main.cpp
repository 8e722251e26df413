// paprsek-client: the OpenGL thin client of a paprsek-server.

#include <iostream>

#include "app/client_app.h"
#include "app/options.h"
#include "app/replay.h"
#include "app/stop_signal.h"

int main(int argc, char** argv) {
  using namespace paprsek::client;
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
