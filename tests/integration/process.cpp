#include "process.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace paprsek::test {
namespace {

using Clock = std::chrono::steady_clock;

std::string tempPath(const char* stem) {
  static std::atomic<int> counter{0};
  return "/tmp/paprsek-it-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + "-" +
         stem + ".log";
}

int left(Clock::time_point deadline) {
  auto ms = std::chrono::duration_cast<Millis>(deadline - Clock::now()).count();
  return ms < 0 ? 0 : int(ms);
}

}  // namespace

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args)
    : stderrPath_(tempPath("stderr")) {
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrPath_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  stdout_ = out[0];
  if (rc != 0) throw std::runtime_error("cannot start " + program);
}

ChildProcess::~ChildProcess() {
  if (!exited_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (stdout_ >= 0) close(stdout_);
  unlink(stderrPath_.c_str());
}

std::string ChildProcess::readLine(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    if (auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    pollfd p{stdout_, POLLIN, 0};
    if (poll(&p, 1, left(deadline)) <= 0) return "";
    char buffer[4096];
    ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n <= 0) return "";
    pending_.append(buffer, size_t(n));
  }
}

std::string ChildProcess::readAll(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  std::string all = std::move(pending_);
  pending_.clear();
  for (;;) {
    pollfd p{stdout_, POLLIN, 0};
    if (poll(&p, 1, left(deadline)) <= 0) return all;
    char buffer[4096];
    ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n <= 0) return all;
    all.append(buffer, size_t(n));
  }
}

void ChildProcess::signal(int sig) {
  if (!exited_) kill(pid_, sig);
}

int ChildProcess::wait(Millis timeout) {
  auto deadline = Clock::now() + timeout;
  while (!exited_) {
    int status = 0;
    pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exited_ = true;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (Clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      exited_ = true;
      status_ = -1;
      break;
    }
    std::this_thread::sleep_for(Millis(5));
  }
  return status_;
}

std::string ChildProcess::stderrText() const {
  std::ifstream in(stderrPath_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> serverArgs(uint16_t port, const std::vector<std::string>& extra) {
  std::vector<std::string> all{
      "--port",   std::to_string(port),        "--threads", "2", "--log-level", "warn",
      "--scenes", PAPRSEK_SOURCE_DIR "/scenes"};
  all.insert(all.end(), extra.begin(), extra.end());
  return all;
}

uint16_t listeningPort(ChildProcess& server) {
  std::string line = server.readLine(Millis(15000));
  auto colon = line.rfind(':');
  if (line.rfind("listening on ", 0) != 0 || colon == std::string::npos)
    throw std::runtime_error("server did not start: '" + line + "'\n" + server.stderrText());
  return uint16_t(std::stoi(line.substr(colon + 1)));
}

ServerProcess::ServerProcess(const std::vector<std::string>& args, uint16_t port)
    : process_(PAPRSEK_SERVER_BIN, serverArgs(port, args)), port_(listeningPort(process_)) {}

ServerProcess::~ServerProcess() {
  int status = stop();
  std::string log = process_.stderrText();
  EXPECT_EQ(status, 0) << "paprsek-server exit status; its log:\n" << log;
  for (const char* report : {"Sanitizer", "runtime error:"})
    EXPECT_EQ(log.find(report), std::string::npos) << log;
}

int ServerProcess::stop(Millis timeout) {
  process_.signal(SIGTERM);
  return process_.wait(timeout);
}

ProbeRun runProbe(uint16_t port, const std::vector<std::string>& args, Millis timeout) {
  std::vector<std::string> all{"--port", std::to_string(port)};
  all.insert(all.end(), args.begin(), args.end());
  ChildProcess probe(PAPRSEK_PROBE_BIN, all);
  ProbeRun run;
  run.output = probe.readAll(timeout);
  run.exitCode = probe.wait(Millis(2000));
  run.errors = probe.stderrText();
  return run;
}

long residentKiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace paprsek::test
