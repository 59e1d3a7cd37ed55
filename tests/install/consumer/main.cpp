// Encloses 1/3 with the installed core. 1/3 is not a double, so a sound enclosure is two adjacent
// doubles; a point interval would mean the directed rounding did not happen.
#include <cmath>
#include <iostream>

#include "fbv/core/interval.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/version.hpp"

int main() {
  fbv::RoundingScope scope;
  const fbv::Interval third = fbv::Interval(1) / fbv::Interval(3);
  std::cout << "fbverify " << fbv::kVersion << ": 1/3 in " << third << "\n";
  return std::nextafter(third.lower(), 1.0) == third.upper() ? 0 : 1;
}
