#pragma once
// How this binary was built; defined in build_info.cpp, which CMake
// generates (bench/CMakeLists.txt) so the flags are the ones really used.

namespace paprsek::bench {

extern const char* const kCompiler;    // id and version
extern const char* const kBuildType;   // e.g. Release
extern const char* const kBuildFlags;  // CMAKE_CXX_FLAGS, per-config flags, project options

}  // namespace paprsek::bench
