#pragma once
// paprsek-bench's command line.

#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "sections/sections.h"

namespace paprsek::bench {

/// What one run was asked to do.
struct Invocation {
  BenchOptions options;
  std::vector<const Section*> sections;
  std::string json;     // write the report here, unless empty
  std::string command;  // the command line, for the report
};

/// Fills `inv` from the flags. Returns an exit status when the program
/// should stop now (--help, --list: 0; a bad flag: 2, after saying why).
std::optional<int> parseCommandLine(int argc, char** argv, Invocation& inv);

}  // namespace paprsek::bench
