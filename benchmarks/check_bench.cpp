// Replay time of one certificate with the default elementary functions and with MPFI's
// (`fbverify check CERT` versus `fbverify check CERT --exact`), in the same run:
// `bench_check CERT` prints wall and CPU times and their ratios (benchmarks/results/check-exact.md).
// CPU time is the steadier figure on a shared machine.
#include <chrono>
#include <cstdio>
#include <ctime>

#include "fbv/checker/check.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_check CERTIFICATE\n");
    return 3;
  }
  double wall[2], cpu[2];
  for (const bool exact : {false, true}) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const fbv::CheckReport r = fbv::check_certificate(argv[1], {.exact = exact});
    cpu[exact] = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    wall[exact] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s wall %8.2f s  cpu %8.2f s  %s  (%s)\n", exact ? "--exact" : "fast", wall[exact], cpu[exact],
                r.replays() ? "replays" : "FAILED", r.elementary_functions.c_str());
  }
  std::printf("--exact / fast: wall %.2f, cpu %.2f\n", wall[1] / wall[0], cpu[1] / cpu[0]);
  return 0;
}
