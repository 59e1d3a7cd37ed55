// Constants of the rover's magnitude for the condition and tuning tests.
#pragma once

#include "fbv/conditions/conditions.hpp"

namespace fbv::test {

// Point constants: the conditions are then decided exactly by the arithmetic.
inline ConditionConstants point_constants() {
  ConditionConstants c;
  c.lambda_max_H = Interval(26.0);
  c.k_g = Interval(13.0);
  c.k_K = Interval(250.0);
  c.k_x = Interval(0.07);
  c.K_min = Interval(128.0);
  c.B_min = Interval(40.0);
  return c;
}

// The same constants as certified enclosures of some width: [witness, proven bound] for the
// suprema, [proven bound, witness] for the infima.
inline ConditionConstants enclosed_constants() {
  ConditionConstants c = point_constants();
  c.lambda_max_H = Interval(26.0, 26.1);
  c.k_g = Interval(13.0, 14.0);
  c.k_K = Interval(250.0, 251.0);
  c.k_x = Interval(0.07, 0.0702);
  c.K_min = Interval(127.5, 128.0);
  c.B_min = Interval(39.8, 40.0);
  return c;
}

}  // namespace fbv::test
