// Expressions of the model file (suspension matrix entries, ranges): parsed once, evaluated on
// double, Interval and Dual<...> scalars. Decimal numbers are enclosed (Interval::from_decimal),
// never rounded to a double, except when evaluating on double (point evaluation, no rigour):
// there a number is its nearest double and a parameter the midpoint of its enclosure. The
// grammar (Python's precedence), powers and constant folding: docs/model-format.md, "Expressions".
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fbv/core/cast.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/model/detail/expression_program.hpp"

namespace fbv {

// Levenshtein distance, for "did you mean" hints (expression names, joint names).
std::size_t edit_distance(std::string_view a, std::string_view b);

class Expression {
 public:
  // `variables` are the names evaluate() receives, in that order; `parameters` are named
  // enclosures (a parameter may be a true interval, e.g. a tolerance). Unknown names and syntax
  // errors throw InputError at `where`, with `column` set to the 1-based column (in characters)
  // of the offending token within `text`.
  static Expression parse(std::string_view text, const std::vector<std::string>& variables,
                          const std::map<std::string, Interval>& parameters,
                          const SourceLocation& where);

  // `variables` must have one entry per variable name given to parse(). Interval and
  // Dual<Interval, N> evaluation needs a RoundingScope; fixed-size scalars do not allocate.
  // Thread-safe: an Expression is immutable once parsed.
  template <class S>
  S evaluate(std::span<const S> variables) const;

  // Where a partial operation may leave its domain for some variables in `box`: a square root
  // of a possibly negative argument, a logarithm (also of a non-integer power x**y =
  // exp(y log x)) of a possibly non-positive one, a division by or a negative power of a value
  // that may be 0, a tangent that may reach a pole. Interval evaluation encloses only the
  // defined part there, so a bound over the box would be unsound: the model loader refuses
  // such entries. Proven by bisecting the box (up to `max_boxes` boxes) until every argument is
  // certainly inside; nullopt when proven, else what could not be proven and the 1-based column
  // of the operation in text(). Needs a RoundingScope.
  struct DomainViolation {
    std::string what;
    int column = 0;
    bool certain = false;  // outside the domain for sure somewhere, not merely not proven inside
  };
  std::optional<DomainViolation> domain_violation(std::span<const Interval> box, int max_boxes = 4096) const;

  // Whether the variable occurs in the text (also where it cancels, as in x**0 or 0*x).
  bool depends_on(int variable) const;
  const std::string& text() const { return text_; }

 private:
  [[noreturn]] void throw_bad_variables(std::size_t given) const;

  std::string text_;
  std::vector<std::string> variable_names_;  // for messages
  std::shared_ptr<const expression_detail::Program> program_;
};

template <class S>
S Expression::evaluate(std::span<const S> variables) const {
  if (!program_ || variables.size() != program_->uses_variable.size()) [[unlikely]]
    throw_bad_variables(variables.size());
  const expression_detail::Program& p = *program_;
  const auto root = static_cast<std::int32_t>(p.nodes.size()) - 1;
  if (p.leaves.empty()) return p.eval<S>(root, variables, nullptr);
  std::array<S, expression_detail::Program::kMaxLeaves> leaf_values;
  p.eval_leaves(variables, leaf_values.data());
  return p.eval<S>(root, variables, leaf_values.data());
}

}  // namespace fbv
