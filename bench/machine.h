#pragma once
// The machine and build a run measured, recorded with every report.

#include "report.h"

namespace paprsek::bench {

/// CPU model (/proc/cpuinfo), logical CPUs and physical cores, SIMD lanes
/// of this build, compiler, build type and flags, and the date (UTC).
Json machineInfo();

}  // namespace paprsek::bench
