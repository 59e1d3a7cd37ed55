#include "fbv/simulate/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fbv {

std::optional<double> settling_time(std::span<const double> t, std::span<const double> x, double final, double tolerance) {
  // The last sample outside the band; the response settles where |e| crosses into it after that.
  const std::size_t n = t.size();
  std::size_t last_outside = n;
  for (std::size_t k = n; k-- > 0;)
    if (std::fabs(x[k] - final) > tolerance) {
      last_outside = k;
      break;
    }
  if (last_outside == n) return t[0];
  if (last_outside + 1 == n) return std::nullopt;
  const double a = std::fabs(x[last_outside] - final), b = std::fabs(x[last_outside + 1] - final);
  return t[last_outside] + (t[last_outside + 1] - t[last_outside]) * (a - tolerance) / (a - b);
}

std::optional<double> settling_time_of_all(std::span<const double> t, const std::vector<std::vector<double>>& x,
                                           std::span<const double> final, double tolerance) {
  std::optional<double> latest = t.front();
  for (std::size_t i = 0; i < x.size() && latest; ++i) {
    const auto settled = settling_time(t, x[i], final[i], tolerance);
    latest = settled ? std::optional(std::max(*latest, *settled)) : std::nullopt;
  }
  return latest;
}

StepResponse step_response(std::span<const double> t, std::span<const double> x, double start, double target,
                           double band) {
  if (t.size() != x.size() || t.size() < 2) throw std::invalid_argument("step_response: need >= 2 samples of t and x");
  const double step = target - start;
  if (step == 0) throw std::invalid_argument("step_response: the target equals the start");
  const double tolerance = band * std::fabs(step), direction = step > 0 ? 1.0 : -1.0;
  const std::size_t n = t.size();
  StepResponse r;
  double integral = 0, peak = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = x[k] - target;
    if (k > 0) {
      const double previous = x[k - 1] - target;
      integral += 0.5 * (t[k] - t[k - 1]) * (e * e + previous * previous);
    }
    peak = std::max(peak, e * direction);
  }
  r.rms_error = std::sqrt(integral / (t[n - 1] - t[0]));
  r.overshoot_percent = 100 * peak / std::fabs(step);
  r.settling_time = settling_time(t, x, target, tolerance);
  return r;
}

}  // namespace fbv
