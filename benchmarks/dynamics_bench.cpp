// Cost of the dynamics algorithms on a random 6-joint chain, in double and over an interval box
// (a branch-and-bound box costs about one of each), measured in the same run so the ratios
// interval / double are meaningful on any machine.
#include <benchmark/benchmark.h>

#include "dynamics/boxes.hpp"
#include "dynamics/random_model.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"

namespace fbv::test {
namespace {

struct Chain {
  Model model;
  ModelTpl<double> point;
  VectorX<Interval> box;
  VectorX<double> q;
};

const Chain& chain() {
  static const Chain c = [] {
    RandomModelGenerator gen(401);
    Chain r;
    r.model = gen.model({.nq = 6, .chain = true});
    r.point = r.model.cast<double>();
    RoundingScope rounding;
    r.box = random_box(gen, gen.vector(6, M_PI), 1e-2, 1e-2).intervals();
    r.q = VectorX<double>(6);
    for (int i = 0; i < 6; ++i) r.q[i] = r.box[i].midpoint();
    return r;
  }();
  return c;
}

void BM_MassMatrixDouble(benchmark::State& s) {
  DataTpl<double> data(chain().point);
  for (auto _ : s) benchmark::DoNotOptimize(mass_matrix(chain().point, data, chain().q));
}
void BM_MassMatrixInterval(benchmark::State& s) {
  RoundingScope rounding;
  DataTpl<Interval> data(chain().model);
  for (auto _ : s) benchmark::DoNotOptimize(mass_matrix(chain().model, data, chain().box));
}
void BM_GravityInterval(benchmark::State& s) {
  RoundingScope rounding;
  DataTpl<Interval> data(chain().model);
  for (auto _ : s) benchmark::DoNotOptimize(gravity_vector(chain().model, data, chain().box));
}
void BM_GravityJacobianInterval(benchmark::State& s) {
  RoundingScope rounding;
  for (auto _ : s) benchmark::DoNotOptimize(gravity_jacobian(chain().model, chain().box));
}
void BM_MassMatrixDerivativesInterval(benchmark::State& s) {
  RoundingScope rounding;
  for (auto _ : s) benchmark::DoNotOptimize(mass_matrix_derivatives(chain().model, chain().box));
}
BENCHMARK(BM_MassMatrixDouble);
BENCHMARK(BM_MassMatrixInterval);
BENCHMARK(BM_GravityInterval);
BENCHMARK(BM_GravityJacobianInterval);
BENCHMARK(BM_MassMatrixDerivativesInterval);

}  // namespace
}  // namespace fbv::test

BENCHMARK_MAIN();
