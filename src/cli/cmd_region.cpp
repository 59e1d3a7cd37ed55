// fbverify region GAINS: the stability regions of Section IV (Fig. 3, Fig. 5) from certified
// constants; docs/region.md says what each level proves.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/region/region.hpp"
#include "fbv/region/region_file.hpp"
#include "fbv/report/region_figures.hpp"

namespace fbv::cli {
namespace {

struct RegionArgs {
  std::string gains, model, slice = "both", out;
  SearchArgs search{.time_limit = 30};
  bool json = false;
};

void print_rectangle(const char* what, const NormRectangle& r, Slice s) {
  const bool active = s == Slice::kActiveRest;
  const std::string p = active ? "p" : "a";
  std::cout << fmt::format("    {:<8} ||x~_{}|| <= {:.4g}, ||xdot_{}|| <= {:.4g} (each alone); box {:.4g} x {:.4g} inside\n",
                           what, p, active ? r.extent.xp : r.extent.xa, p, active ? r.extent.vp : r.extent.va,
                           active ? r.inscribed.xp : r.inscribed.xa, active ? r.inscribed.vp : r.inscribed.va);
}

void print_screen(const RegionResult& r, const GainsOnModel& in) {
  if (r.guaranteed)
    std::cout << fmt::format("REGION GUARANTEED: level {:.6g} of xi_sound (all four norms, docs/region.md)\n", r.sound.level);
  else
    std::cout << "NOT GUARANTEED: " << r.why_not << "\n";
  std::cout << fmt::format("model {}, gains {}, alpha = {:.6g}{}\n", in.robot.name, r.gains, in.alpha,
                           in.alpha_chosen ? " (chosen by fbverify)" : "");
  std::cout << fmt::format("l < 0 for 0 < ||n|| < {:.4g} (mu {:.4g}, kappa {:.4g}); D: ||x~_p|| <= {:.4g}, ||x~_a|| <= {}\n",
                           r.origin.radius, r.origin.mu, r.origin.kappa, r.constants.passive_reach,
                           std::isfinite(r.constants.active_reach) ? fmt::format("{:.4g}", r.constants.active_reach)
                                                                   : std::string("unbounded (continuous joints)"));
  std::cout << fmt::format("sound level {:.6g} (limited by {}{}; {} cells{}), region xi_sound + alpha/2 a~'K_I a~ < level{}\n",
                           r.sound.level, to_string(r.sound.limited_by),
                           r.sound.limited_by == Limit::kPassiveDomain || r.sound.limited_by == Limit::kActiveDomain
                               ? ": shrunk to fit D"
                               : "",
                           r.sound.cells, r.sound.budget_exhausted ? ", budget exhausted" : "",
                           r.guaranteed ? "" : " (NOT guaranteed)");
  std::cout << fmt::format("  analytic inner level {:.4g}: {{psi <= c}} inside the origin ball for every c below it\n",
                           r.sound.inner);
  std::cout << fmt::format("  integrator started at zero, arm at rest: the integral term is <= {:.4g}\n",
                           r.integrator_from_zero);
  if (r.guaranteed && std::isfinite(r.constants.active_reach))
    std::cout << fmt::format("  assumes targets x_a,d at least {:.4g} (the region's ||x~_a|| extent) inside every active range\n",
                             active_target_margin(r));
  for (const auto& s : r.slices) {
    std::cout << fmt::format("slice {}: paper's construction level {:.6g} (limited by {}; not an invariance proof)\n",
                             to_string(s.slice), s.paper.level, to_string(s.paper.limited_by));
    print_rectangle("sound:", s.sound_rectangle, s.slice);
    print_rectangle("paper:", s.paper_rectangle, s.slice);
  }
}

int region(const RegionArgs& a) {
  std::vector<Slice> slices;
  if (a.slice == "both")
    slices = {Slice::kActiveRest, Slice::kPassiveRest};
  else if (const auto s = slice_from_string(a.slice))
    slices = {*s};
  else
    throw InputError({"--slice"}, "--slice must be active-rest, passive-rest or both, not '" + a.slice + "'");
  const ConstantsOptions copts = constants_options(a.search, a.json);
  const GainsOnModel in = load_gains_on_model(a.gains, a.model, copts);
  RegionOptions ro;
  ro.time_limit_seconds = a.search.time_limit;
  if (!a.out.empty()) create_output_folder(a.out, "--out");
  const RegionResult r = compute_region(in.robot, in.gains, in.alpha_enclosure, in.report, copts, slices, ro);
  if (!a.out.empty()) {
    RegionFile::write(r, std::filesystem::path(a.out) / "region.json");
    write_region_figures(r, a.out);
  }
  if (a.json)
    std::cout << RegionFile::to_json(r).dump(2) << "\n";
  else
    print_screen(r, in);
  if (r.guaranteed) return exit_code::kSuccess;
  // Gains that fail a condition for sure: 1; undecided gains, or certified gains whose region is
  // not proven (a constant too loose, e.g. lambda_min(H)): 2.
  return r.verdict == Verdict::kNotCertified ? exit_code::kNotCertified : exit_code::kInconclusive;
}

RegionArgs g_args;

}  // namespace

void register_region(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("region", "stability regions (paper Section IV, Fig. 3 / Fig. 5) with {l > 0} excluded");
  cmd->add_option("gains", g_args.gains, "gains file")->required();
  cmd->add_option("--model", g_args.model, "model file (default: the gains file's `model:`)");
  cmd->add_option("--slice", g_args.slice, "active-rest, passive-rest or both (default)");
  cmd->add_option("--out", g_args.out, "write region.json, region-<slice>.svg and CSVs into this folder");
  add_search_options(cmd, g_args.search);  // --time-limit also bounds each level search
  cmd->add_flag("--json", g_args.json, "JSON output");
  cmd->callback([&runner] { runner = [] { return guarded([] { return region(g_args); }); }; });
}

}  // namespace fbv::cli
