// The words of a report: the verdict sentence, what to tighten, relative margins, numbers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

double relative(double margin, double value, double threshold) {
  if (std::isnan(margin)) return 0.0;
  double scale = 0.0;
  for (double s : {value, threshold})
    if (std::isfinite(s)) scale = std::max(scale, std::fabs(s));
  const double r = std::isinf(margin) || scale == 0.0 ? std::copysign(margin == 0.0 ? 0.0 : 1.0, margin) : margin / scale;
  return std::clamp(r, -1.0, 1.0);
}

// "(46)", "(46) and (48)", "(46), (48) and (50)".
std::string id_list(const std::vector<const ConditionRow*>& rows) {
  std::string s;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) s += i + 1 == rows.size() ? " and " : ", ";
    s += "(" + rows[i]->id + ")";
  }
  return s;
}

std::vector<const ConditionRow*> deciding_with(const Result& r, Truth t) {
  std::vector<const ConditionRow*> out;
  for (const auto& c : r.conditions)
    if (c.decides && c.truth == t) out.push_back(&c);
  return out;
}

}  // namespace

Bounds relative_margin(const ConditionRow& c) {
  const double low = relative(c.margin.lower, c.value.lower, c.threshold.upper);
  const double high = relative(c.margin.upper, c.value.upper, c.threshold.lower);
  switch (c.truth) {
    case Truth::kHolds: return {low, low};
    case Truth::kViolated: return {high, high};
    case Truth::kUndecided: return {low, high};
  }
  return {low, high};
}

std::string what_to_tighten(const Result& r, const std::vector<std::string>& uses) {
  std::vector<const ConstantRow*> loose, unproven;
  for (const auto& k : r.constants) {
    if (std::find(uses.begin(), uses.end(), k.name) == uses.end()) continue;
    if (k.status == "not_proven")
      unproven.push_back(&k);
    else if (k.relative_gap() > 0.0)
      loose.push_back(&k);
  }
  std::string s;
  for (const auto* k : unproven) s += (s.empty() ? "" : ", ") + k->name;
  if (!s.empty()) s += (unproven.size() == 1 ? " is" : " are") + std::string(" not proven (see the note under Constants)");
  if (loose.empty())
    return s.empty() ? "the constants are tight: the margin straddles 0 by rounding only; change the gains or alpha" : s;
  std::sort(loose.begin(), loose.end(), [](const ConstantRow* a, const ConstantRow* b) { return a->relative_gap() > b->relative_gap(); });
  if (loose.size() > 2) loose.resize(2);
  s += s.empty() ? "tighten " : "; tighten ";
  bool budget = false;
  for (std::size_t i = 0; i < loose.size(); ++i) {
    const ConstantRow& k = *loose[i];
    budget = budget || k.status == "budget_exhausted";
    s += fmt::format("{}{} (relative gap {}, {})", i ? " and " : "", k.name, format_percent(k.relative_gap()),
                     k.status == "budget_exhausted" ? "time budget exhausted" : "gap target reached");
  }
  const std::string this_run = budget ? (r.time_limit_seconds > 0 ? fmt::format(" (this run: {} s)", r.time_limit_seconds) : "")
                                      : (r.relative_gap > 0 ? fmt::format(" (this run: {})", r.relative_gap) : "");
  return s + ": rerun with " + (budget ? "a larger --time-limit" : "a smaller --gap") + this_run;
}

std::string advice_for(const Result& r, const ConditionRow& c) {
  if (c.truth == Truth::kHolds) return "";
  if (c.truth == Truth::kViolated || !c.decides) return c.advice;
  return what_to_tighten(r, c.uses) + (c.advice.empty() ? "" : "; " + c.advice);
}

std::string verdict_sentence(const Result& r) {
  switch (r.verdict) {
    case Verdict::kCertified: {
      const ConditionRow* tightest = nullptr;
      for (const auto& c : r.conditions)
        if (c.decides && (!tightest || relative_margin(c).lower < relative_margin(*tightest).lower)) tightest = &c;
      return fmt::format(
          "Certified: with alpha = {} these gains satisfy the sufficient conditions (45)-(50) for every value the "
          "constants can take on the declared domain, which proves the set point locally exponentially stable there{}.",
          format_number(r.alpha),
          tightest ? fmt::format(" (smallest relative margin: {} in ({}))", format_percent(relative_margin(*tightest).lower), tightest->id)
                   : "");
    }
    case Verdict::kNotCertified: {
      const auto violated = deciding_with(r, Truth::kViolated);
      return fmt::format(
          "Not certified: {} {} violated for sure (even the attained values of the constants break {}); the conditions "
          "are only sufficient, so this does not prove the closed loop unstable.",
          id_list(violated), violated.size() == 1 ? "is" : "are", violated.size() == 1 ? "it" : "them");
    }
    case Verdict::kInconclusive: {
      const auto undecided = deciding_with(r, Truth::kUndecided);
      std::vector<std::string> uses;
      for (const auto* c : undecided) uses.insert(uses.end(), c->uses.begin(), c->uses.end());
      return fmt::format("Inconclusive: {} {} undecided (the margin's enclosure contains 0); {}.", id_list(undecided),
                         undecided.size() == 1 ? "is" : "are", what_to_tighten(r, uses));
    }
  }
  return "";
}

std::string format_number(double x) {
  if (std::isinf(x)) return x > 0 ? "+∞" : "-∞";
  if (x == 0.0) return "0";  // also -0, a rounded bound
  return fmt::format("{:.6g}", x);
}

std::string format_percent(double fraction) { return fmt::format("{:.3g}%", 100.0 * fraction); }

std::string format_bounds(const Bounds& b) {
  const std::string lo = format_number(b.lower), hi = format_number(b.upper);
  return lo == hi ? lo : "[" + lo + ", " + hi + "]";
}

std::string truth_label(const ConditionRow& c) {
  return c.decides ? to_string(c.truth) : std::string("(info) ") + to_string(c.truth);
}

}  // namespace fbv::report
