// The Table II metrics on signals whose RMS error, settling time and overshoot are known in
// closed form (first-order lag) or by an independent scan of a 16x finer sampling (damped
// oscillation), for random steps up and down.
#include "fbv/simulate/step_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace fbv::test {
namespace {

struct Signal {
  std::vector<double> t, x;
};

// x(t) = start + (target - start) * (1 - e(t)) sampled at n + 1 points of [0, T].
Signal sampled(const std::function<double(double)>& e, double start, double target, double T, int n) {
  Signal s;
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    s.t.push_back(t);
    s.x.push_back(start + (target - start) * (1 - e(t)));
  }
  return s;
}

struct Step {
  double start, target;
};

std::vector<Step> random_steps(int count) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Step> steps;
  while (static_cast<int>(steps.size()) < count) {
    const Step s{u(rng), u(rng)};
    if (std::fabs(s.target - s.start) > 0.1) steps.push_back(s);
  }
  return steps;
}

TEST(StepMetrics, FirstOrderLagHasClosedFormRmsAndSettlingAndNoOvershoot) {
  const double tau = 0.4, T = 5;
  for (const auto& [start, target] : random_steps(20)) {
    const Signal s = sampled([&](double t) { return std::exp(-t / tau); }, start, target, T, 20000);
    const StepResponse r = step_response(s.t, s.x, start, target);
    const double step = std::fabs(target - start);
    // int_0^T (step e^{-t/tau})^2 dt = step^2 tau/2 (1 - e^{-2T/tau})
    const double rms = step * std::sqrt(tau / 2 * (1 - std::exp(-2 * T / tau)) / T);
    EXPECT_NEAR(r.rms_error, rms, 1e-6 * rms);
    ASSERT_TRUE(r.settling_time);
    EXPECT_NEAR(*r.settling_time, tau * std::log(1 / kSettlingBand), 1e-6);  // e^{-t/tau} = 0.02
    EXPECT_EQ(r.overshoot_percent, 0.0);
  }
}

TEST(StepMetrics, DampedOscillationHasTheSecondOrderOvershootAndScannedSettling) {
  const double zeta = 0.3, omega = 4, T = 8;
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  const auto e = [&](double t) {
    return std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const double overshoot = 100 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));  // 37.2%
  for (const auto& [start, target] : random_steps(20)) {
    const Signal s = sampled(e, start, target, T, 8000), fine = sampled(e, start, target, T, 128000);
    const StepResponse r = step_response(s.t, s.x, start, target);
    EXPECT_NEAR(r.overshoot_percent, overshoot, 1e-3);
    // Independently: the last fine sample outside the band.
    double last_outside = 0;
    for (std::size_t k = 0; k < fine.t.size(); ++k)
      if (std::fabs(fine.x[k] - target) > kSettlingBand * std::fabs(target - start)) last_outside = fine.t[k];
    ASSERT_TRUE(r.settling_time);
    EXPECT_NEAR(*r.settling_time, last_outside, 2e-3);
    EXPECT_GT(*r.settling_time, 2.5);  // several oscillations leave the band
  }
}

TEST(StepMetrics, ConstantRmsAndUnsettledResponse) {
  // Stuck halfway: the error is half the step throughout, the response never settles, and
  // a signal short of its target has no overshoot.
  const std::vector<double> t{0, 1, 2, 3}, x{1.5, 1.5, 1.5, 1.5};
  const StepResponse r = step_response(t, x, 1, 2);
  EXPECT_DOUBLE_EQ(r.rms_error, 0.5);
  EXPECT_FALSE(r.settling_time);
  EXPECT_EQ(r.overshoot_percent, 0.0);
  // Going 0.5 past the target of a downward step of 2 is 25% overshoot.
  const StepResponse down = step_response(t, std::vector<double>{2, 0.5, -0.5, 0}, 2, 0);
  EXPECT_DOUBLE_EQ(down.overshoot_percent, 25.0);
  ASSERT_TRUE(down.settling_time);
  EXPECT_DOUBLE_EQ(*down.settling_time, 2 + 0.46 / 0.5);  // |e| from 0.5 to 0 crosses 0.04 at 2.92
}

TEST(StepMetrics, RejectsZeroStepsAndMismatchedSamples) {
  const std::vector<double> t{0, 1}, x{1, 1};
  EXPECT_THROW(step_response(t, x, 1, 1), std::invalid_argument);
  EXPECT_THROW(step_response(t, std::vector<double>{1}, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace fbv::test
