// JSON form of certified constants (fbverify constants --json, and inside certificates).
#pragma once

#include <nlohmann/json.hpp>

#include "fbv/problems/constant_problem.hpp"

namespace fbv {

nlohmann::json constants_to_json(const ConstantsReport& report);

// [lower, upper], the JSON form of every enclosure fbverify prints.
nlohmann::json interval_json(const Interval& x);

}  // namespace fbv
