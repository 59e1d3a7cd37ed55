#include "fbv/problems/constant_id.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>

namespace fbv {

namespace {
using enum ConstantId;
using enum ConstantFamily;
using enum ConstantDomain;
constexpr Sense kSup = Sense::kSupremum, kInf = Sense::kInfimum;
constexpr std::array<ConstantInfo, 16> kTable{{
    {kLambdaMaxH, "lambda_max_H", kSup, kMassMatrix, kFull},
    {kLambdaMinH, "lambda_min_H", kInf, kMassMatrix, kFull},
    {kMaxNormG, "max_norm_g", kSup, kGravity, kFull},
    {kKg, "k_g", kSup, kGravity, kFull},
    {kKC, "k_C", kSup, kCoriolis, kFull},
    {kKK, "k_K", kSup, kSuspension, kPassive},
    {kKB, "k_B", kSup, kSuspension, kPassive},
    {kKx, "k_x", kSup, kEquilibrium, kFull},
    {kMinLambdaMinKs, "min_lambda_min_K_s", kInf, kSuspension, kKxBall},
    {kMinLambdaMinBs, "min_lambda_min_B_s", kInf, kSuspension, kKxBall},
    {kMaxLambdaMaxKs, "max_lambda_max_K_s", kSup, kSuspension, kPassive},
    {kMaxLambdaMaxBs, "max_lambda_max_B_s", kSup, kSuspension, kPassive},
    {kMaxSkewKs, "max_skew_K_s", kSup, kSuspension, kPassive},
    {kMaxSkewBs, "max_skew_B_s", kSup, kSuspension, kPassive},
    {kKKPaper, "k_K_paper", kSup, kSuspension, kPassive},
    {kKBPaper, "k_B_paper", kSup, kSuspension, kPassive},
}};
constexpr bool in_id_order() {
  for (std::size_t i = 0; i < kTable.size(); ++i)
    if (static_cast<std::size_t>(kTable[i].id) != i) return false;
  return true;
}
static_assert(in_id_order(), "the table is indexed by ConstantId");
}  // namespace

std::span<const ConstantInfo> constant_table() { return kTable; }

const ConstantInfo& info_of(ConstantId id) { return kTable[static_cast<std::size_t>(id)]; }

const char* to_string(ConstantId id) { return info_of(id).name; }

std::optional<ConstantId> constant_id_of(std::string_view name) {
  const auto it = std::find_if(kTable.begin(), kTable.end(), [&](const ConstantInfo& c) { return c.name == name; });
  if (it == kTable.end()) return std::nullopt;
  return it->id;
}

std::vector<std::string> names_of(std::span<const ConstantId> ids) {
  std::vector<std::string> names;
  for (const ConstantId id : ids) names.emplace_back(to_string(id));
  return names;
}

void to_json(nlohmann::json& j, ConstantId id) { j = to_string(id); }

}  // namespace fbv
