#pragma once
// --replay: shows a recording with no server, as fast as it can, and
// prints what each frame cost the client (decode, upload, draw), so the
// client's own cost is measured alone.

#include "app/options.h"

namespace paprsek::client {

int runReplay(const ClientOptions& options);

}  // namespace paprsek::client
