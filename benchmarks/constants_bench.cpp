// CLI benchmark: wall time and boxes to certify every constant of a model, with 1 and with all
// threads in the same run (the thread-scaling ratio), against the targets.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "fbv/constants/constants.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_constants MODEL [relative-gap] [time-limit-per-constant]\n");
    return 3;
  }
  const fbv::RobotModel robot = fbv::load_robot_model(argv[1]);
  fbv::ConstantsOptions o;
  o.relative_gap = argc > 2 ? std::atof(argv[2]) : 1e-3;
  o.time_limit_seconds = argc > 3 ? std::atof(argv[3]) : 60;
  double wall[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    o.threads = run == 0 ? 1 : 0;
    const auto start = std::chrono::steady_clock::now();
    const fbv::ConstantsReport r = fbv::compute_constants(robot, o);
    wall[run] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s threads\n%-20s %10s %10s %9s %8s\n", run == 0 ? "1" : "all", "constant", "rel.gap", "boxes",
                "seconds", "status");
    for (const auto& c : r.constants)
      std::printf("%-20s %10.2e %10zu %9.3f %8s\n", c.name(), c.relative_gap(), c.boxes, c.seconds,
                  fbv::bnb::to_string(c.status));
  }
  std::printf("total wall: 1 thread %.2f s, all threads %.2f s, speed-up %.2f\n", wall[0], wall[1], wall[0] / wall[1]);
  return 0;
}
