#include "app/stop_signal.h"

#include <csignal>

namespace paprsek::client {
namespace {

volatile std::sig_atomic_t stop = 0;

void onStopSignal(int) { stop = 1; }

}  // namespace

void installStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

bool stopRequested() { return stop != 0; }

}  // namespace paprsek::client
