#pragma once
// Running the real paprsek-client in tests: a virtual X display (Xvfb,
// Mesa's software OpenGL), a paprsek-server on a chosen loopback port, and
// the client's --events lines to wait on.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "process.h"
#include "render/texture/image.h"

namespace paprsek::test {

/// Xvfb on a free display number; DISPLAY points at it while it lives.
class VirtualDisplay {
 public:
  VirtualDisplay();
  const std::string& display() const { return display_; }

 private:
  ChildProcess xvfb_;
  std::string display_;
};

/// Call before a test opens an OpenGL context in its own process. Mesa's
/// driver is unloaded at exit and leaves allocations LeakSanitizer cannot
/// attribute to any module, so such a process skips the leak check at
/// exit; every other sanitizer check, and the leak check of the tests that
/// open no window, stay.
void expectGlDriverInProcess();

/// paprsek-server on `port` (0: any free one) with the shipped scenes.
class TestServer {
 public:
  explicit TestServer(uint16_t port = 0);
  uint16_t port() const { return port_; }
  ChildProcess& process() { return process_; }

 private:
  ChildProcess process_;
  uint16_t port_ = 0;
};

/// paprsek-client --events --no-vsync `args`, its stdout lines kept.
class ClientProcess {
 public:
  explicit ClientProcess(const std::vector<std::string>& args);
  /// The next line containing `text` (every line read is kept); "" when
  /// none comes in time.
  std::string waitFor(const std::string& text, Millis timeout = Millis(20000));
  /// Waits for exit, reads the rest; the exit status.
  int finish(Millis timeout = Millis(30000));
  const std::vector<std::string>& lines() const { return lines_; }
  std::string log() const;  // all lines and stderr, for failure messages
  ChildProcess& process() { return process_; }

 private:
  ChildProcess process_;
  std::vector<std::string> lines_;
};

/// A fresh folder under the system's temporary directory, removed with
/// what it holds when the test that made it has passed; a failed test's
/// files stay there to be looked at.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& stem);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  /// The path of `name` inside it.
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};
/// Writes `text` to `path`.
void writeFile(const std::string& path, const std::string& text);
/// Peak signal-to-noise ratio in dB over RGB; 0 for different sizes.
double psnr(const Image8& a, const Image8& b);
/// The index of the first line at or after `from` containing `text`; -1 if none.
int findLine(const std::vector<std::string>& lines, const std::string& text, int from = 0);
/// The unsigned number right after `prefix` in `line`; 0 when there is none.
uint64_t numberAfter(const std::string& line, const std::string& prefix);

}  // namespace paprsek::test
