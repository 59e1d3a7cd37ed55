// Replay time of one certificate with the default elementary functions and with MPFI's
// (`fbverify check CERT` versus `fbverify check CERT --exact`), in the same run:
// `bench_check CERT` prints both wall times and their ratio (benchmarks/results/check-exact.md).
#include <chrono>
#include <cstdio>

#include "fbv/checker/check.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_check CERTIFICATE\n");
    return 3;
  }
  double wall[2];
  for (const bool exact : {false, true}) {
    const auto start = std::chrono::steady_clock::now();
    const fbv::CheckReport r = fbv::check_certificate(argv[1], {.exact = exact});
    wall[exact] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s %9.2f s  %s  (%s)\n", exact ? "--exact" : "fast", wall[exact], r.ok() ? "passed" : "FAILED",
                r.elementary_functions.c_str());
  }
  std::printf("--exact / fast: %.2f\n", wall[1] / wall[0]);
  return 0;
}
