// The seed explorer's throughput: samples per second at nets of about 10k
// cells, on 1 and 2 threads, idle and beside a busy-loop process (the UI or
// another job competes for the cores in real use). One sample = two plane
// sections through the seed, a Cauchy integration and its measurements.
// Prints a Markdown table (docs/performance.md).
//
//   build/release/bin/bench_sweep [--repeats R]

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "design/example_guides.h"
#include "io/mesh_io.h"
#include "operations/seed_sweep.h"

#include "bench_timing.h"

using namespace wm;

namespace {

SweepPlan planOn(std::shared_ptr<GuideSurface> guide, double ell, int grid, int angles) {
  SweepPlan p;
  p.design.guide = std::move(guide);
  p.design.settings.edgeLength = ell;
  p.seeds = sweepGridSeeds(p.design.guide, grid, grid, "+z");
  for (int k = 0; k < angles; ++k) p.anglesDeg.push_back(90.0 * k / angles);
  return p;
}

// A child process that spins until killed.
pid_t startBusyLoop() {
  const pid_t pid = fork();
  if (pid == 0) {
    volatile unsigned long x = 0;
    for (;;) x = x + 1;
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
  struct Case {
    const char* name;
    SweepPlan plan;
  };
  std::vector<Case> cases;
  cases.push_back({"cap (example), ℓ = 1.6", planOn(std::make_shared<GuideSurface>(makeExampleGuide("cap")), 1.6, 4, 4)});
  const std::string mushroom = std::string(WM_SOURCE_DIR) + "/data/meshes/cgal/mushroom.off";
  if (access(mushroom.c_str(), R_OK) == 0)
    cases.push_back({"mushroom (data/meshes/cgal), ℓ = 0.01", planOn(std::make_shared<GuideSurface>(readGuideFile(mushroom)), 0.01, 4, 4)});
  std::printf("| guide | samples | mean cells per net | threads | beside | seconds | samples/s |\n|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    std::vector<SweepSample> rows = runSweep(c.plan, 1, 1, 2);  // warm: the guide's BVH is built once, not in the first row
    for (bool busy : {false, true})
      for (int threads : {1, 2}) {
        const pid_t child = busy ? startBusyLoop() : -1;
        const double s = bench::medianSeconds(repeats, [&] { rows = runSweep(c.plan, 1, 1, threads); });
        if (child > 0) {
          kill(child, SIGKILL);
          waitpid(child, nullptr, 0);
        }
        double cells = 0;
        for (const SweepSample& r : rows) cells += r.liveCells;
        std::printf("| %s | %zu | %.0f | %d | %s | %.3f | %.1f |\n", c.name, rows.size(), rows.empty() ? 0.0 : cells / rows.size(), threads,
                    busy ? "a busy loop" : "idle", s, rows.size() / s);
      }
  }
  return 0;
}
