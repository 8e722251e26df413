#pragma once
// Child processes for the integration tests: a real paprsek-server on a
// loopback port picked by the kernel, and runs of the real paprsek-probe.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace paprsek::test {

using Millis = std::chrono::milliseconds;

/// Runs a program; stdout to a pipe, stderr to a file. Killed if still
/// running when destroyed.
class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Reads stdout up to the next newline; "" on timeout or end of output.
  std::string readLine(Millis timeout);
  /// Reads stdout to its end.
  std::string readAll(Millis timeout);
  /// Sends a signal (SIGTERM, SIGINT...).
  void signal(int sig);
  /// The exit status, or -1 when the process is still running after
  /// `timeout` (it is then killed). A death by signal N gives 128 + N.
  int wait(Millis timeout);
  std::string stderrText() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int stdout_ = -1;
  std::string pending_;  // stdout read past the last line returned
  std::string stderrPath_;
  bool exited_ = false;
  int status_ = 0;
};

/// paprsek-server --port 0 with the shipped scenes, 2 threads, warnings
/// only, plus `args`; returns once it listens. When destroyed it stops the
/// server and fails the test if the server did not exit cleanly or a
/// sanitizer reported anything.
class ServerProcess {
 public:
  explicit ServerProcess(const std::vector<std::string>& args = {}, uint16_t port = 0);
  ~ServerProcess();
  uint16_t port() const { return port_; }
  ChildProcess& process() { return process_; }
  /// SIGTERM and the exit status (-1: did not stop in time).
  int stop(Millis timeout = Millis(5000));

 private:
  ChildProcess process_;
  uint16_t port_ = 0;
};

/// The arguments ServerProcess starts paprsek-server with.
std::vector<std::string> serverArgs(uint16_t port, const std::vector<std::string>& extra);
/// Waits for a starting server's "listening on ADDRESS:PORT" line; the port.
uint16_t listeningPort(ChildProcess& server);

struct ProbeRun {
  int exitCode = -1;
  std::string output;
  std::string errors;
};

/// Runs paprsek-probe --port PORT `args` to completion.
ProbeRun runProbe(uint16_t port, const std::vector<std::string>& args,
                  Millis timeout = Millis(30000));

/// A process's resident memory (VmRSS in /proc/PID/status) in KiB; -1 if
/// it cannot be read.
long residentKiB(pid_t pid);

}  // namespace paprsek::test
