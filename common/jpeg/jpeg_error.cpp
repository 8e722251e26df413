#include "jpeg/jpeg_error.h"

#include <jerror.h>

#include <cstdlib>

namespace paprsek::jpeg {
namespace {

ErrorTrap& trapOf(j_common_ptr cinfo) {
  // `manager` is the trap's first member: libjpeg hands back its address.
  return *reinterpret_cast<ErrorTrap*>(cinfo->err);
}

[[noreturn]] void leave(j_common_ptr cinfo) {
  ErrorTrap& trap = trapOf(cinfo);
  trap.manager.format_message(cinfo, trap.message);
  std::longjmp(trap.jump, 1);
}

void onMessage(j_common_ptr cinfo, int level) {
  if (level < 0) leave(cinfo);  // a warning: corrupt data, stop as on an error
}

}  // namespace

void install(ErrorTrap& trap, jpeg_common_struct& cinfo) {
  cinfo.err = jpeg_std_error(&trap.manager);
  trap.manager.error_exit = leave;
  trap.manager.emit_message = onMessage;
}

void failOutOfMemory(jpeg_common_struct& cinfo) {
  cinfo.err->msg_code = JERR_OUT_OF_MEMORY;
  cinfo.err->msg_parm.i[0] = 0;  // the message's "case" number
  cinfo.err->error_exit(&cinfo);
  std::abort();  // error_exit does not return
}

}  // namespace paprsek::jpeg
