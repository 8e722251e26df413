#include "machine.h"

#include <ctime>
#include <fstream>
#include <set>
#include <thread>

#include "build_info.h"
#include "render/simd/lanes.h"

namespace paprsek::bench {
namespace {

/// The value of a "key : value" line of /proc/cpuinfo, or "".
std::string valueOf(const std::string& line) {
  size_t colon = line.find(':');
  if (colon == std::string::npos) return "";
  size_t begin = line.find_first_not_of(" \t", colon + 1);
  return begin == std::string::npos ? "" : line.substr(begin);
}

struct CpuInfo {
  std::string model = "unknown";
  int physicalCores = 0;  // distinct (physical id, core id) pairs
};

CpuInfo readCpuInfo() {
  CpuInfo info;
  std::ifstream in("/proc/cpuinfo");
  std::set<std::pair<std::string, std::string>> cores;
  std::string physical;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0 && info.model == "unknown") info.model = valueOf(line);
    if (line.rfind("physical id", 0) == 0) physical = valueOf(line);
    if (line.rfind("core id", 0) == 0) cores.insert({physical, valueOf(line)});
  }
  info.physicalCores = int(cores.size());
  return info;
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace

Json machineInfo() {
  CpuInfo cpu = readCpuInfo();
  return {{"cpu", cpu.model},
          {"logical_cpus", std::thread::hardware_concurrency()},
          {"physical_cores", cpu.physicalCores},
          {"native_lanes", kNativeLanes},
          {"compiler", kCompiler},
          {"build_type", kBuildType},
          {"build_flags", kBuildFlags},
          {"date", utcNow()}};
}

}  // namespace paprsek::bench
