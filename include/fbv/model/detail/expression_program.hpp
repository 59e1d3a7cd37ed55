// The compiled form of an Expression (include/fbv/model/expression.hpp): the post-order program
// that src/model/expression.cpp lays a parsed expression out as, and its evaluator. Not part of
// the contract; in a header so that the evaluator template can be instantiated for any scalar.
#pragma once

#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "fbv/core/dual.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/core/scalar.hpp"

namespace fbv::expression_detail {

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
decltype(auto) constant(const Constant& c) {
  using V = typename Value<S>::Type;
  if constexpr (std::is_same_v<V, double>)
    return c.value;
  else if constexpr (std::is_same_v<V, Interval>)
    return (c.enclosure);  // a reference: no copy
  else
    return V(constant<V>(c));
}

template <class A, class B>
auto combine(Combine how, const A& a, const B& b) {
  switch (how) {
    case Combine::kAdd: return a + b;
    case Combine::kSubtract: return a - b;
    case Combine::kMultiply: return a * b;
    case Combine::kDivide: break;
  }
  return a / b;
}

template <class S>
S Program::apply(Op op, const S& v, int exponent) {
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
void Program::eval_leaves(std::span<const S> x, S* values) const {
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
S Program::eval(std::int32_t node, std::span<const S> x, const S* leaf_values) const {
  const Node& n = nodes[node];
  switch (n.op) {
    case Op::kConstant: return S(constant<S>(constants[n.a]));
    case Op::kVariable: return x[n.a];
    case Op::kShared: return leaf_values[n.a];
    case Op::kSum:
    case Op::kProduct: return eval_nary(n, x, leaf_values);
    default: return apply(n.op, eval(n.a, x, leaf_values), n.b);
  }
}

template <class S>
S Program::eval_nary(const Node& n, std::span<const S> x, const S* leaf_values) const {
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

}  // namespace fbv::expression_detail
