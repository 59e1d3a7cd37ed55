// Cost of the interval algorithms on a 6-joint chain (printed, not asserted: a box of branch
// and bound costs about one of each).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "boxes.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "random_model.hpp"

namespace fbv::test {
namespace {

// The best of several batches: other processes only ever add time.
template <class F>
void time_microseconds(const char* what, int repetitions, F&& f) {
  constexpr int kBatches = 10;
  f();  // warm-up
  double best = INFINITY;
  for (int b = 0; b < kBatches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < repetitions / kBatches; ++r) f();
    const std::chrono::duration<double, std::micro> elapsed =
        std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count() / (repetitions / kBatches));
  }
  std::cout << "[ timing   ] 6-joint chain, Interval box: " << what << ": " << best << " us\n";
  ::testing::Test::RecordProperty(what, std::to_string(best));
}

TEST(DynamicsTiming, SixJointChainOnIntervals) {
  RandomModelGenerator gen(401);
  const Model model = gen.model({.nq = 6, .chain = true});
  DataTpl<Interval> data(model);
  RoundingScope rounding;
  const VectorX<Interval> q = random_box(gen, gen.vector(6, M_PI), 1e-2, 1e-2).intervals();
  const VectorX<Interval> qd = random_box(gen, gen.vector(6, 2.0), 1e-2, 1e-2).intervals();
  const VectorX<Interval> qdd = random_box(gen, gen.vector(6, 5.0), 1e-2, 1e-2).intervals();
  constexpr int kRepetitions = 2000;
  time_microseconds("mass_matrix", kRepetitions, [&] { mass_matrix(model, data, q); });
  time_microseconds("gravity_vector", kRepetitions, [&] { gravity_vector(model, data, q); });
  time_microseconds("rnea", kRepetitions, [&] { rnea(model, data, q, qd, qdd); });
  time_microseconds("coriolis_times_velocity", kRepetitions,
                    [&] { coriolis_times_velocity(model, data, q, qd); });
  time_microseconds("gravity_jacobian<6>", kRepetitions, [&] { gravity_jacobian<6>(model, q); });
  time_microseconds("gravity_jacobian<Dynamic>", kRepetitions, [&] { gravity_jacobian(model, q); });
  time_microseconds("mass_matrix_derivatives<6>", kRepetitions / 4,
                    [&] { mass_matrix_derivatives<6>(model, q); });
  time_microseconds("mass_matrix_derivatives<Dynamic>", kRepetitions / 4,
                    [&] { mass_matrix_derivatives(model, q); });
}

}  // namespace
}  // namespace fbv::test
