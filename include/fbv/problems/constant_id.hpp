// The constants fbverify certifies, by identifier. One table says, for each, the name every
// output and saved format writes, whether it is a supremum or an infimum, which of the model's
// functions it bounds (the file that builds its problem, see constants.hpp) and the domain it is
// searched over. Names are mapped to identifiers once, where they are read (command line,
// certificates, result files); inside, constants are never compared as strings.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fbv {

enum class Sense { kSupremum, kInfimum };

// In the order compute_constants() reports them.
enum class ConstantId {
  kLambdaMaxH,       // lambda_max_H: max over D of lambda_max(H)
  kLambdaMinH,       // lambda_min_H: min over D of lambda_min(H)
  kMaxNormG,         // max_norm_g: max over D of ||g||
  kKg,               // k_g: max over D of ||dg/dx||
  kKC,               // k_C: the Coriolis bound
  kKK,               // k_K: the stiffness slope (35)
  kKB,               // k_B: the damping slope (38)
  kKx,               // k_x: max ||x_p|| over the equilibria in D
  kMinLambdaMinKs,   // min_lambda_min_K_s, over ||x_p|| <= k_x
  kMinLambdaMinBs,   // min_lambda_min_B_s, over ||x_p|| <= k_x
  kMaxLambdaMaxKs,   // max_lambda_max_K_s
  kMaxLambdaMaxBs,   // max_lambda_max_B_s
  kMaxSkewKs,        // max_skew_K_s: max ||(K_s - K_s^T)/2||
  kMaxSkewBs,        // max_skew_B_s
  kKKPaper,          // k_K_paper: the paper's (27), for comparison only (not a bound)
  kKBPaper,          // k_B_paper: the paper's (28), likewise
};

enum class ConstantFamily { kMassMatrix, kGravity, kCoriolis, kEquilibrium, kSuspension };

enum class ConstantDomain {
  kFull,     // every coordinate of D
  kPassive,  // the passive coordinates (K_s and B_s depend on x_p only)
  kKxBall,   // the passive coordinates with ||x_p|| <= k_x
};

struct ConstantInfo {
  ConstantId id;
  const char* name;
  Sense sense;
  ConstantFamily family;
  ConstantDomain domain;
};

std::span<const ConstantInfo> constant_table();  // every constant, in ConstantId's order
const ConstantInfo& info_of(ConstantId id);
const char* to_string(ConstantId id);  // its name
std::optional<ConstantId> constant_id_of(std::string_view name);  // nullopt: no constant has this name
std::vector<std::string> names_of(std::span<const ConstantId> ids);  // for messages
// Found by argument-dependent lookup wherever a ConstantId is, so that JSON gets the name, never
// the enum's number.
void to_json(nlohmann::json& j, ConstantId id);

}  // namespace fbv
