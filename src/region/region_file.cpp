#include "fbv/region/region_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/io/json_file.hpp"
#include "fbv/io/output_file.hpp"

namespace fbv {
namespace {

nlohmann::json norms_json(const Norms& n) {
  return {{"x_tilde_p", n.xp}, {"x_tilde_a", n.xa}, {"x_dot_p", n.vp}, {"x_dot_a", n.va}};
}

nlohmann::json xi_json(const XiCoefficients& k) {
  return {{"h", k.h}, {"alpha", k.alpha}, {"q", k.q}, {"m", k.m}, {"G", k.G}};
}

nlohmann::json level_json(const LevelResult& l) {
  return {{"level", l.level}, {"limited_by", to_string(l.limited_by)}, {"cells", l.cells},
          {"budget_exhausted", l.budget_exhausted}};
}

nlohmann::json constants_json(const RegionConstants& c) {
  nlohmann::json floors = nlohmann::json::array();
  for (const auto& f : c.floors) floors.push_back({{"radius", f.radius}, {"min_lambda_min_K_s", f.K_s}, {"min_lambda_min_B_s", f.B_s}});
  return {{"alpha", {c.alpha.lower(), c.alpha.upper()}},
          {"lambda_max_H", c.lambda_max_H()},
          {"lambda_min_H", c.lambda_min_H},
          {"lambda_max_K", c.lambda_max_K},
          {"lambda_max_B", c.lambda_max_B},
          {"lambda_min_K_P_minus_K_I_over_alpha", c.lambda_min_KPI},
          {"lambda_min_K_D", c.lambda_min_KD},
          {"lambda_min_K_I", c.lambda_min_KI},
          {"lambda_max_K_I", c.lambda_max_KI},
          {"m_tot_g", c.m_tot_g},
          {"max_norm_g", c.max_norm_g},
          {"k_g", c.k_g()},
          {"k_C", c.k_C},
          {"k_K", c.k_K()},
          {"k_B", c.k_B},
          {"k_x", c.k_x()},
          {"max_skew_K_s", c.skew_K()},
          {"max_skew_B_s", c.skew_B()},
          {"suspension_floors", floors},
          {"passive_reach", c.passive_reach},
          {"active_reach", std::isfinite(c.active_reach) ? nlohmann::json(c.active_reach) : nlohmann::json("unbounded")}};
}

// JSON writes infinities (and NaN) as null: read back as +inf, the only non-finite value a
// region's numbers take (an unbounded level or reach).
constexpr double kInfinity = std::numeric_limits<double>::infinity();
double number(const nlohmann::json& x) { return x.is_null() ? kInfinity : x.get<double>(); }

Verdict verdict_from(const std::string& text) {
  for (Verdict v : {Verdict::kCertified, Verdict::kNotCertified, Verdict::kInconclusive})
    if (text == to_string(v)) return v;
  throw std::invalid_argument("unknown verdict '" + text + "'");
}

Limit limit_from(const std::string& text) {
  for (Limit l : {Limit::kEll, Limit::kPassiveDomain, Limit::kActiveDomain, Limit::kSearchBox, Limit::kBudget,
                  Limit::kOrigin, Limit::kOriginBall})
    if (text == to_string(l)) return l;
  throw std::invalid_argument("unknown limit '" + text + "'");
}

Norms norms_from(const nlohmann::json& j) {
  return {number(j.at("x_tilde_p")), number(j.at("x_tilde_a")), number(j.at("x_dot_p")), number(j.at("x_dot_a"))};
}

NormRectangle rectangle_from(const nlohmann::json& j) { return {norms_from(j.at("extent")), norms_from(j.at("inscribed"))}; }

XiCoefficients xi_from(const nlohmann::json& k) {
  return {number(k.at("h")), number(k.at("alpha")), number(k.at("q")), number(k.at("m")), number(k.at("G"))};
}

LevelResult level_from(const nlohmann::json& l) {
  LevelResult r;
  r.level = number(l.at("level"));
  r.limited_by = limit_from(l.at("limited_by").get<std::string>());
  r.cells = l.at("cells").get<std::size_t>();
  r.budget_exhausted = l.at("budget_exhausted").get<bool>();
  return r;
}

// The file records the side of each enclosure the region estimate uses (constants_json); read
// back, an enclosure is what that side proves.
Interval at_most(double upper) { return Interval::raw(-kInfinity, upper); }

RegionConstants constants_from(const nlohmann::json& j) {
  RegionConstants c;
  c.alpha = Interval(number(j.at("alpha").at(0)), number(j.at("alpha").at(1)));
  c.conditions.lambda_max_H = at_most(number(j.at("lambda_max_H")));
  c.lambda_min_H = number(j.at("lambda_min_H"));
  c.lambda_max_K = number(j.at("lambda_max_K"));
  c.lambda_max_B = number(j.at("lambda_max_B"));
  c.lambda_min_KPI = number(j.at("lambda_min_K_P_minus_K_I_over_alpha"));
  c.lambda_min_KD = number(j.at("lambda_min_K_D"));
  c.lambda_min_KI = number(j.at("lambda_min_K_I"));
  c.lambda_max_KI = number(j.at("lambda_max_K_I"));
  c.m_tot_g = number(j.at("m_tot_g"));
  c.max_norm_g = number(j.at("max_norm_g"));
  c.conditions.k_g = at_most(number(j.at("k_g")));
  c.k_C = number(j.at("k_C"));
  c.conditions.k_K = at_most(number(j.at("k_K")));
  c.k_B = number(j.at("k_B"));
  c.conditions.k_x = at_most(number(j.at("k_x")));
  c.conditions.skew_K = at_most(number(j.at("max_skew_K_s")));
  c.conditions.skew_B = at_most(number(j.at("max_skew_B_s")));
  for (const auto& f : j.at("suspension_floors"))
    c.floors.push_back({number(f.at("radius")), number(f.at("min_lambda_min_K_s")), number(f.at("min_lambda_min_B_s"))});
  if (!c.floors.empty()) {  // the first floor is over the ball of k_x: the minima (48)-(50) use
    c.conditions.K_min = Interval::raw(c.floors.front().K_s, kInfinity);
    c.conditions.B_min = Interval::raw(c.floors.front().B_s, kInfinity);
  }
  c.passive_reach = number(j.at("passive_reach"));
  const auto& active = j.at("active_reach");
  c.active_reach = active.is_number() ? active.get<double>() : std::numeric_limits<double>::infinity();
  return c;
}

}  // namespace

nlohmann::json RegionFile::to_json(const RegionResult& r) {
  nlohmann::json j;
  j["format_version"] = kFormatVersion;
  j["model"] = r.model;
  j["gains"] = r.gains;
  j["verdict"] = to_string(r.verdict);
  j["guaranteed"] = r.guaranteed;
  if (!r.guaranteed) j["why_not"] = r.why_not;
  j["n_passive"] = r.n_passive;
  j["norms"] = {"x_tilde_p", "x_tilde_a", "x_dot_p", "x_dot_a"};
  j["xi_form"] = "h/2 (||x_dot|| + alpha ||x_tilde||)^2 + q/2 ||x_tilde||^2 + m ||x_tilde_p|| + G ||x_tilde||";
  j["xi_paper"] = xi_json(r.xi_paper);
  j["xi_sound"] = xi_json(r.xi_sound);
  j["inside"] = "xi_sound(norms) + alpha/2 a_tilde^T K_I a_tilde < sound.level, ||x_tilde_p|| <= passive_reach, "
                "||x_tilde_a|| <= active_reach (strict; a_tilde = 0: integrator preloaded with K_I^-1 g_a(x_d))";
  j["origin_ball"] = {{"mu", r.origin.mu}, {"kappa", r.origin.kappa}, {"radius", r.origin.radius}};
  j["sound"] = level_json(r.sound);
  j["sound"]["proven"] = r.guaranteed;
  j["sound"]["inner_level"] = r.sound.inner;
  j["integral_term_zero_integrator_at_rest"] = r.integrator_from_zero;
  j["active_target_margin"] = active_target_margin(r);
  j["constants"] = constants_json(r.constants);
  j["slices"] = nlohmann::json::array();
  for (const auto& s : r.slices) {
    nlohmann::json e;
    e["slice"] = to_string(s.slice);
    e["level"] = r.sound.level;
    e["proven"] = r.guaranteed;
    e["rectangle"] = {{"extent", norms_json(s.sound_rectangle.extent)}, {"inscribed", norms_json(s.sound_rectangle.inscribed)}};
    e["paper"] = level_json(s.paper);
    e["paper"]["proven"] = false;
    e["paper"]["rectangle"] = {{"extent", norms_json(s.paper_rectangle.extent)},
                               {"inscribed", norms_json(s.paper_rectangle.inscribed)}};
    e["constants"] = j["constants"];
    e["figure"] = fmt::format("region-{}.svg", to_string(s.slice));
    j["slices"].push_back(e);
  }
  return j;
}

RegionResult RegionFile::from_json(const nlohmann::json& j, const std::string& source) {
  try {
    if (j.contains("format_version") && j["format_version"].get<int>() > kFormatVersion)
      throw InputError({source}, fmt::format("format_version {} is newer than this fbverify's {}: read it with the "
                                             "fbverify that wrote it",
                                             j["format_version"].get<int>(), kFormatVersion));
    RegionResult r;
    r.model = j.at("model").get<std::string>();
    r.gains = j.at("gains").get<std::string>();
    r.verdict = verdict_from(j.at("verdict").get<std::string>());
    r.guaranteed = j.at("guaranteed").get<bool>();
    r.why_not = j.value("why_not", "");
    r.n_passive = j.at("n_passive").get<int>();
    r.xi_paper = xi_from(j.at("xi_paper"));
    r.xi_sound = xi_from(j.at("xi_sound"));
    const auto& ball = j.at("origin_ball");
    r.origin = {number(ball.at("mu")), number(ball.at("kappa")), number(ball.at("radius"))};
    r.sound = level_from(j.at("sound"));
    // Written since the analytic inner level exists; 0, a valid floor of the level, before.
    r.sound.inner = j["sound"].contains("inner_level") ? number(j["sound"]["inner_level"]) : 0.0;
    r.integrator_from_zero = number(j.at("integral_term_zero_integrator_at_rest"));
    r.constants = constants_from(j.at("constants"));
    for (const auto& e : j.at("slices")) {
      SliceRegion s;
      const std::string name = e.at("slice").get<std::string>();
      const std::optional<Slice> slice = slice_from_string(name);
      if (!slice) throw std::invalid_argument("unknown slice '" + name + "'");
      s.slice = *slice;
      s.paper = level_from(e.at("paper"));
      s.paper_rectangle = rectangle_from(e.at("paper").at("rectangle"));
      s.sound_rectangle = rectangle_from(e.at("rectangle"));
      r.slices.push_back(s);
    }
    return r;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // nlohmann's type and key errors, and ours
    throw InputError({source}, std::string("not a region.json of `fbverify region`: ") + e.what());
  }
}

RegionResult RegionFile::read(const std::filesystem::path& file) {
  return from_json(read_json_file(file, kMaxModelFileBytes, "region file (the region.json of `fbverify region --out`)",
                                  "the region.json of `fbverify region --out`"),
                   file.string());
}

void RegionFile::write(const RegionResult& r, const std::filesystem::path& file) {
  write_output_file(file, to_json(r).dump(2) + "\n", "region");
}

}  // namespace fbv
