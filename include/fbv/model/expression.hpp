// Expressions of the model file (suspension matrix entries, ranges): parsed once, evaluated on
// double, Interval and Dual<...> scalars. Decimal numbers are enclosed (Interval::from_decimal),
// never rounded to a double, except when evaluating on double (point evaluation, no rigour):
// there a number is its nearest double and a parameter the midpoint of its enclosure.
//
// Grammar (Python's precedence, so the authors' Python-syntax data reads as they meant it):
//           expr   := term (('+'|'-') term)*
//           term   := unary (('*'|'/') unary)*
//           unary  := ('-'|'+') unary | power          -x**2 is -(x**2), as in Python
//           power  := atom (('^'|'**') unary)?         right-associative: 2**3**2 is 2**9
//           atom   := number | name | name '(' expr ')' | '(' expr ')'
//           functions: sin cos tan sqrt exp log abs;  constant: pi
// A power whose exponent is a constant integer (x**2, x**-1, x**(1+1)) is an integer power
// (tight: even powers are nonnegative on every interval). Any other power is exp(y*log(x)),
// which is only meaningful for x > 0: where x <= 0 the double result is NaN and the interval
// result encloses only the part of the box where x > 0 (as sqrt and log do), so callers must
// prove the arguments inside their domains first (domain_violation; the model loader does).
//
// Subexpressions without variables are computed once at parse time, both as an Interval
// enclosure and as a double; a constant that is not finite (1/0, log(-1)) is an input error.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "fbv/core/cast.hpp"
#include "fbv/core/dual.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/core/scalar.hpp"
#include "fbv/io/input_error.hpp"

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

  // Implementation detail, public so that the evaluator template can live in this header.
  // Node fields by op: kConstant a = index in constants; kVariable a = variable index; kShared
  // a = index in Program::leaves (computed once per evaluation); kSum, kProduct a, b = first
  // operand in operands and operand count (>= 2); the functions a = argument node, and b = the
  // integer exponent for kPower. kSinCos occurs only among the leaves: the sine, by a sincos
  // call that also gives the next leaf, the cosine.
  enum class Op : std::uint8_t {
    kConstant,
    kVariable,
    kShared,
    kSum,
    kProduct,
    kNegate,
    kSquare,
    kPower,
    kSin,
    kCos,
    kTan,
    kSqrt,
    kExp,
    kLog,
    kAbs,
    kSinCos,
  };
  struct Node {
    Op op;
    std::int32_t a = 0, b = 0;
  };
  // An operand of a sum or product and how it joins the ones before it (the first operand's
  // `combine` is kAdd or kMultiply). A constant operand names a constant, not a node, so that
  // it joins as a scalar of the value type: Dual * Interval costs no gradient product.
  enum class Combine : std::uint8_t { kAdd, kSubtract, kMultiply, kDivide };
  struct Operand {
    std::int32_t index;
    Combine combine;
    bool constant;
  };
  struct Constant {
    Interval enclosure;
    double value;  // the double evaluation of the same subexpression
  };
  struct Program {
    // Functions of one variable that occur repeatedly (the polynomial entries repeat qPitch**4
    // dozens of times, the damping entries cos(qPitch)), computed once per evaluation into a
    // stack buffer of this many scalars; further ones are ordinary nodes.
    static constexpr std::size_t kMaxLeaves = 16;

    std::vector<Node> nodes;  // post-order: every node after its arguments, the root last
    std::vector<Operand> operands;
    std::vector<Constant> constants;
    std::vector<Node> leaves;         // a: the variable, b: the exponent of kPower
    std::vector<bool> uses_variable;  // one per variable name
    // Diagnostics only: the text offset (0-based) of each node's operator or function name,
    // of each operand's joining operator, and of each leaf's first occurrence; -1 for none.
    std::vector<std::int32_t> node_at, operand_at, leaf_at;

    template <class S>
    static S apply(Op op, const S& v, int exponent);
    template <class S>
    void eval_leaves(std::span<const S> x, S* values) const;
    template <class S>
    S eval(std::int32_t node, std::span<const S> x, const S* leaf_values) const;
    template <class S>
    S eval_nary(const Node& n, std::span<const S> x, const S* leaf_values) const;
  };

 private:
  [[noreturn]] void throw_bad_variables(std::size_t given) const;

  std::string text_;
  std::vector<std::string> variable_names_;  // for messages
  std::shared_ptr<const Program> program_;
};

namespace expression_detail {

// A constant joins a scalar S as a scalar of S's value type: double and Interval themselves,
// Dual<T, N> its T (for nested duals, second derivatives, a constant inner dual).
template <class S>
struct Value {
  using Type = S;
};
template <class T, int N>
struct Value<Dual<T, N>> {
  using Type = T;
};

template <class S>
decltype(auto) constant(const Expression::Constant& c) {
  using V = typename Value<S>::Type;
  if constexpr (std::is_same_v<V, double>)
    return c.value;
  else if constexpr (std::is_same_v<V, Interval>)
    return (c.enclosure);  // a reference: no copy
  else
    return V(constant<V>(c));
}

template <class A, class B>
auto combine(Expression::Combine how, const A& a, const B& b) {
  switch (how) {
    case Expression::Combine::kAdd: return a + b;
    case Expression::Combine::kSubtract: return a - b;
    case Expression::Combine::kMultiply: return a * b;
    case Expression::Combine::kDivide: break;
  }
  return a / b;
}

}  // namespace expression_detail

template <class S>
S Expression::evaluate(std::span<const S> variables) const {
  if (!program_ || variables.size() != program_->uses_variable.size()) [[unlikely]]
    throw_bad_variables(variables.size());
  const Program& p = *program_;
  const auto root = static_cast<std::int32_t>(p.nodes.size()) - 1;
  if (p.leaves.empty()) return p.eval<S>(root, variables, nullptr);
  std::array<S, Program::kMaxLeaves> leaf_values;
  p.eval_leaves(variables, leaf_values.data());
  return p.eval<S>(root, variables, leaf_values.data());
}

template <class S>
S Expression::Program::apply(Op op, const S& v, int exponent) {
  switch (op) {
    case Op::kNegate: return -v;
    case Op::kSquare: return sqr(v);
    case Op::kPower: return pow(v, exponent);
    case Op::kSin: return sin(v);
    case Op::kCos: return cos(v);
    case Op::kTan: return tan(v);
    case Op::kSqrt: return sqrt(v);
    case Op::kExp: return exp(v);
    case Op::kLog: return log(v);
    case Op::kAbs: return abs(v);
    default: __builtin_unreachable();  // the parser gives only the unary ops above
  }
}

template <class S>
void Expression::Program::eval_leaves(std::span<const S> x, S* values) const {
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Node& leaf = leaves[i];
    if (leaf.op == Op::kSinCos) {
      auto sc = sincos(x[leaf.a]);
      values[i] = std::move(sc.sin);
      values[++i] = std::move(sc.cos);
    } else {
      values[i] = apply(leaf.op, x[leaf.a], leaf.b);
    }
  }
}

template <class S>
S Expression::Program::eval(std::int32_t node, std::span<const S> x, const S* leaf_values) const {
  const Node& n = nodes[node];
  switch (n.op) {
    case Op::kConstant: return S(expression_detail::constant<S>(constants[n.a]));
    case Op::kVariable: return x[n.a];
    case Op::kShared: return leaf_values[n.a];
    case Op::kSum:
    case Op::kProduct: return eval_nary(n, x, leaf_values);
    default: return apply(n.op, eval(n.a, x, leaf_values), n.b);
  }
}

template <class S>
S Expression::Program::eval_nary(const Node& n, std::span<const S> x, const S* leaf_values) const {
  using expression_detail::combine;
  using expression_detail::constant;
  const Operand* o = operands.data() + n.a;
  const Operand* const end = o + n.b;
  // Parsing folds leading constants into one, so a constant first operand is followed by a
  // variable one; joining the two directly avoids lifting the constant to S.
  S acc = o->constant ? S(combine(o[1].combine, constant<S>(constants[o->index]),
                                  eval(o[1].index, x, leaf_values)))
                      : eval(o->index, x, leaf_values);
  for (o += o->constant ? 2 : 1; o != end; ++o)
    acc = o->constant ? S(combine(o->combine, acc, constant<S>(constants[o->index])))
                      : S(combine(o->combine, acc, eval(o->index, x, leaf_values)));
  return acc;
}

}  // namespace fbv
