#include "fbv/core/selftest.hpp"

#include <cfenv>
#include <cstdio>

#include "fbv/core/interval.hpp"

namespace fbv {
namespace {

std::string hex(unsigned v) {
  char t[16];
  std::snprintf(t, sizeof t, "0x%04x", v);
  return t;
}

}  // namespace

std::vector<SelfTestCheck> run_selftest() {
  std::vector<SelfTestCheck> checks;
  const int mode_before = std::fegetround();
  const std::uint32_t csr = mxcsr::read();
  checks.push_back({"flush-to-zero off", (csr & mxcsr::kFlushToZero) == 0, "MXCSR " + hex(csr)});
  checks.push_back(
      {"denormals-are-zero off", (csr & mxcsr::kDenormalsAreZero) == 0, "MXCSR " + hex(csr)});
  {
    RoundingScope scope;
    const Interval third = Interval(1.0) / Interval(3.0);
    checks.push_back({"1/3 has non-zero width", third.lower() < third.upper(), to_string(third)});
    const Interval root2 = sqrt(Interval(2.0));
    // lo^2 <= 2 <= hi^2 proven with directed products.
    const bool encloses = certainly_le(sqr(Interval(root2.lower())), Interval(2.0)) &&
                          certainly_ge(sqr(Interval(root2.upper())), Interval(2.0));
    checks.push_back({"sqrt(2) has non-zero width and encloses sqrt(2)",
                      root2.lower() < root2.upper() && encloses, to_string(root2)});
    const Interval tenth = Interval::from_decimal("0.1");
    checks.push_back({"0.1 is enclosed by two doubles", tenth.lower() < tenth.upper(),
                      to_string(tenth)});
    const Interval s = sin(Interval::pi());
    checks.push_back({"sin(pi) encloses 0", s.contains(0.0), to_string(s)});
  }
  checks.push_back({"rounding mode restored after interval work", std::fegetround() == mode_before,
                    "mode " + std::to_string(std::fegetround())});
  bool refused = false;
  try {
    (void)(Interval(1.0) / Interval(3.0));
  } catch (const RoundingError&) {
    refused = true;
  }
  checks.push_back({"interval work outside a RoundingScope is refused", refused,
                    refused ? "RoundingError thrown" : "no error: bounds could be wrong"});
  return checks;
}

}  // namespace fbv
