// paprsek-bench: measures the renderer against its own baselines and
// against Embree. Prints plain text tables, writes JSON (--json) for
// bench/make_benchmarks_md.py. A program, not a test: exit status 1 only
// when a correctness check (ray agreement) fails, 2 on bad input.

#include <iostream>

#include "cli.h"
#include "context.h"
#include "machine.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include "embree_tracer.h"
#endif

namespace {

using namespace paprsek::bench;

Json optionsJson(const Invocation& inv) {
  const BenchOptions& o = inv.options;
  Json j = {{"command", inv.command},
            {"full", o.full},
            {"reps", o.reps},
            {"frames", o.frames},
            {"threads", o.threads},
            {"mesh_size", {o.meshSize.width, o.meshSize.height}},
            {"generated_triangles", o.generatedTriangles},
            {"embree_quality", o.embreeQuality},
            {"scenes", o.scenes},
            {"light_counts", o.lightCounts},
            {"object_counts", o.objectCounts}};
  for (const Section* s : inv.sections) j["sections"].push_back(s->name);
  return j;
}

int run(const Invocation& inv) {
  Report report;
  Json machine = machineInfo();
#ifdef PAPRSEK_HAVE_EMBREE
  machine["embree"] = embreeInfo();
#endif
  report.setMachine(machine);
  report.setOptions(optionsJson(inv));
  std::cout << "paprsek-bench on " << machine["cpu"].get<std::string>() << ", "
            << machine["logical_cpus"] << " logical CPUs, " << (inv.options.full ? "full" : "short")
            << " run" << std::endl;
  Context ctx(inv.options, report);
  for (const Section* s : inv.sections) {
    std::cout << "\n== " << s->name << ": " << s->what << std::endl;
    s->run(ctx);
  }
  if (!inv.json.empty()) report.write(inv.json);
  std::cout << (ctx.failed() ? "\nFAILED: a correctness check failed (see above)\n"
                             : "\nall checks passed\n");
  return ctx.failed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Invocation inv;
  try {
    if (auto status = paprsek::bench::parseCommandLine(argc, argv, inv)) return *status;
    return run(inv);
  } catch (const std::exception& e) {
    std::cerr << "paprsek-bench: " << e.what() << "\n";
    return 2;
  }
}
