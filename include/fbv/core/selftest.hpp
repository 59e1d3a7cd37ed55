// Run-time checks of the floating-point environment that every bound depends on.
#pragma once

#include <string>
#include <vector>

namespace fbv {

struct SelfTestCheck {
  std::string name;
  bool passed;
  std::string detail;
};

std::vector<SelfTestCheck> run_selftest();

}  // namespace fbv
