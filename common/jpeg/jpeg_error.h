#pragma once
// libjpeg's error handling made usable from C++: errors, and warnings too
// (as TurboJPEG's TJFLAG_STOPONWARNING does), jump back to the setjmp of
// the call that started the work, with libjpeg's message kept, instead of
// exiting the process as libjpeg's default handler does.

#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE

#include <jpeglib.h>

namespace paprsek::jpeg {

struct ErrorTrap {
  jpeg_error_mgr manager{};
  std::jmp_buf jump{};
  char message[JMSG_LENGTH_MAX] = {};
};

/// Installs `trap` as `cinfo`'s error manager (call before jpeg_create_*).
/// After a failure, setjmp(trap.jump) returns 1 and trap.message says why.
void install(ErrorTrap& trap, jpeg_common_struct& cinfo);

/// Ends the work in progress with libjpeg's "out of memory" error: for
/// callbacks that cannot let a C++ exception pass through libjpeg.
[[noreturn]] void failOutOfMemory(jpeg_common_struct& cinfo);

}  // namespace paprsek::jpeg
