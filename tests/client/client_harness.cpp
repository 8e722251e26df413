#include "client_harness.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PAPRSEK_LEAK_CHECKED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define PAPRSEK_LEAK_CHECKED 1
#endif

namespace {
std::atomic<bool> glDriverInProcess{false};
}  // namespace

#ifdef PAPRSEK_LEAK_CHECKED
// LeakSanitizer asks this at exit (its documented hook).
extern "C" int __lsan_is_turned_off() { return glDriverInProcess ? 1 : 0; }
#endif

namespace paprsek::test {

void expectGlDriverInProcess() { glDriverInProcess = true; }

VirtualDisplay::VirtualDisplay()
    : xvfb_("/usr/bin/Xvfb",
            {"-displayfd", "1", "-screen", "0", "1600x1000x24", "-nolisten", "tcp", "-noreset"}) {
  std::string number = xvfb_.readLine(Millis(10000));
  if (number.empty()) throw std::runtime_error("Xvfb did not start: " + xvfb_.stderrText());
  display_ = ":" + number;
  setenv("DISPLAY", display_.c_str(), 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  // Mesa's driver is unloaded at exit and leaves allocations LeakSanitizer
  // cannot attribute to any module: leak checks stay with the in-process
  // tests; programs started from here keep every other sanitizer check.
  const char* asan = getenv("ASAN_OPTIONS");
  std::string options = asan ? std::string(asan) + ":detect_leaks=0" : "detect_leaks=0";
  setenv("ASAN_OPTIONS", options.c_str(), 1);
}

TestServer::TestServer(uint16_t port)
    : process_(PAPRSEK_SERVER_BIN, {"--port", std::to_string(port), "--threads", "2", "--log-level",
                                    "warn", "--scenes", PAPRSEK_SOURCE_DIR "/scenes"}) {
  std::string line = process_.readLine(Millis(15000));
  auto colon = line.rfind(':');
  if (line.rfind("listening on ", 0) != 0 || colon == std::string::npos)
    throw std::runtime_error("server did not start: '" + line + "'\n" + process_.stderrText());
  port_ = uint16_t(std::stoi(line.substr(colon + 1)));
}

ClientProcess::ClientProcess(const std::vector<std::string>& args)
    : process_(PAPRSEK_CLIENT_BIN, [&] {
        std::vector<std::string> all{"--events", "--no-vsync", "--max-seconds", "60"};
        all.insert(all.end(), args.begin(), args.end());
        return all;
      }()) {}

std::string ClientProcess::waitFor(const std::string& text, Millis timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto left = std::chrono::duration_cast<Millis>(deadline - std::chrono::steady_clock::now());
    std::string line = process_.readLine(left);
    if (line.empty()) continue;
    lines_.push_back(line);
    if (line.find(text) != std::string::npos) return line;
  }
  return "";
}

int ClientProcess::finish(Millis timeout) {
  int status = process_.wait(timeout);
  std::string errors = process_.stderrText();
  for (const char* report : {"ERROR: AddressSanitizer", "runtime error:"})
    EXPECT_EQ(errors.find(report), std::string::npos) << errors;
  std::string rest = process_.readAll(Millis(500));
  size_t start = 0;
  for (size_t nl; (nl = rest.find('\n', start)) != std::string::npos; start = nl + 1)
    lines_.push_back(rest.substr(start, nl - start));
  return status;
}

std::string ClientProcess::log() const {
  std::string all;
  for (const std::string& l : lines_) all += l + "\n";
  return all + "stderr:\n" + process_.stderrText();
}

ScratchDir::ScratchDir(const std::string& stem)
    : path_((std::filesystem::temp_directory_path() /
             ("paprsek-client-" + std::to_string(getpid()) + "-" + stem))
                .string()) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  if (::testing::Test::HasFailure()) {
    std::fprintf(stderr, "the failed test's files are in %s\n", path_.c_str());
    return;
  }
  std::error_code ignored;  // a destructor must not throw
  std::filesystem::remove_all(path_, ignored);
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

double psnr(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(255.0 * 255.0 / (sum / double(a.pixels.size())));
}

int findLine(const std::vector<std::string>& lines, const std::string& text, int from) {
  for (int i = std::max(from, 0); i < int(lines.size()); ++i)
    if (lines[size_t(i)].find(text) != std::string::npos) return i;
  return -1;
}

uint64_t numberAfter(const std::string& line, const std::string& prefix) {
  const size_t at = line.find(prefix);
  if (at == std::string::npos) return 0;
  return std::strtoull(line.c_str() + at + prefix.size(), nullptr, 10);
}

}  // namespace paprsek::test
