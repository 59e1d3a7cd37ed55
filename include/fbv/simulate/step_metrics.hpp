// The columns of the paper's Table II for one joint's step response x(t) from `start` to
// `target` (samples at increasing times t[0] = 0 .. t[last] = T):
//   RMS tracking error  sqrt(1/T int_0^T (x - target)^2 dt), trapezoidal rule, in x's unit;
//   settling time       the first time after which |x - target| stays within band * |target - start|
//                       (the 2% band), interpolated linearly between samples; none if the last
//                       sample is still outside the band;
//   overshoot           100 * max(0, max_t (x - target) sign(target - start)) / |target - start|,
//                       in percent of the step.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace fbv {

struct StepResponse {
  double rms_error = 0;
  std::optional<double> settling_time;
  double overshoot_percent = 0;
};

inline constexpr double kSettlingBand = 0.02;

// The first time after which |x - final| stays within `tolerance`, interpolated linearly between
// samples; none if the last sample is outside. t and x as for step_response.
std::optional<double> settling_time(std::span<const double> t, std::span<const double> x, double final, double tolerance);
// The latest of the settling times of the series x[i] towards final[i] (t.front() if all start
// settled): when every one of them has settled; none if one has not.
std::optional<double> settling_time_of_all(std::span<const double> t, const std::vector<std::vector<double>>& x,
                                           std::span<const double> final, double tolerance);

// Throws std::invalid_argument if the step is zero, the sizes differ or there are fewer than
// two samples.
StepResponse step_response(std::span<const double> t, std::span<const double> x, double start, double target,
                           double band = kSettlingBand);

}  // namespace fbv
