#include "context.h"

#include <algorithm>
#include <iostream>

namespace paprsek::bench {

ThreadPool& Context::pool(int threads) {
  auto& p = pools_[threads];
  if (!p) p = makeThreadPool(threads);
  return *p;
}

int Context::maxThreads() const {
  return *std::max_element(options_.threads.begin(), options_.threads.end());
}

void Context::fail(const std::string& section, const std::string& why) {
  failed_ = true;
  report_.note(section, "FAILED: " + why);
  std::cout << "FAILED (" << section << "): " << why << "\n";
}

}  // namespace paprsek::bench
