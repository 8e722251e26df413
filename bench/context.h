#pragma once
// What every section gets: the options, the report, one thread pool per
// thread count, and the run's verdict.

#include <map>
#include <memory>

#include "options.h"
#include "render/core/thread_pool.h"
#include "report.h"

namespace paprsek::bench {

/// Agreement below this fraction of rays fails the run.
inline constexpr double kMinAgreement = 0.999;

class Context {
 public:
  Context(const BenchOptions& options, Report& report) : options_(options), report_(report) {}

  const BenchOptions& options() const { return options_; }
  Report& report() { return report_; }
  /// The pool of `threads` threads, made on first use and kept.
  ThreadPool& pool(int threads);
  int maxThreads() const;

  /// Records a failed check: the run then exits non-zero.
  void fail(const std::string& section, const std::string& why);
  bool failed() const { return failed_; }

 private:
  const BenchOptions& options_;
  Report& report_;
  std::map<int, std::unique_ptr<ThreadPool>> pools_;
  bool failed_ = false;
};

}  // namespace paprsek::bench
