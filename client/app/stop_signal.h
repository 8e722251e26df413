#pragma once
// SIGINT and SIGTERM end the client cleanly (Bye to the server, window
// closed) instead of killing it mid-frame.

namespace paprsek::client {

void installStopSignals();
bool stopRequested();

}  // namespace paprsek::client
