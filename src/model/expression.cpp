// Parser of model-file expressions: a tokenizer and a recursive-descent parser that builds a
// small tree, folds constant subexpressions (Interval and double, exactly as the evaluator
// would compute them), then lays the tree out in post-order for evaluation.
#include "fbv/model/expression.hpp"

#include <algorithm>
#include <cfenv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace fbv {

namespace {

using expression_detail::Combine;
using expression_detail::Constant;
using expression_detail::Node;
using expression_detail::Op;
using expression_detail::Operand;
using expression_detail::Program;

// Bounds the recursion of the parser and of the evaluator (a level adds at most five tree
// levels: exp(y*log(x)) inside a sum of products), so that hostile input cannot overflow the
// stack. Python's parser has the same limit; real entries nest fewer than 10 levels.
constexpr int kMaxNesting = 200;

constexpr const char* kOperators = "+, -, *, /, ** or ^";

struct Function {
  const char* name;
  Op op;
};
constexpr Function kFunctions[] = {{"sin", Op::kSin},   {"cos", Op::kCos}, {"tan", Op::kTan},
                                   {"sqrt", Op::kSqrt}, {"exp", Op::kExp}, {"log", Op::kLog},
                                   {"abs", Op::kAbs}};

const Function* find_function(std::string_view name) {
  for (const Function& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

std::string function_list() {
  std::string s;
  for (const Function& f : kFunctions) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

// The double nearest to a decimal (strtod rounds in the current mode).
double nearest_double(std::string_view decimal) {
  const std::string s(decimal);
  TemporaryRounding nearest(FE_TONEAREST);
  double x = std::strtod(s.c_str(), nullptr);
  fp_barrier(x);
  return x;
}

constexpr std::string_view kPiDigits = "3.14159265358979323846264338327950288419716939937510";

std::string lowercase(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return r;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

namespace {

enum class Tok : std::uint8_t {
  kNumber,
  kName,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kPower,
  kLeft,
  kRight,
  kComma,
  kEnd
};

struct Token {
  Tok kind;
  std::size_t begin, end;  // byte offsets in the text
};

// The parse tree. Constant subtrees are folded as they are built, so a constant is a leaf.
struct Ast {
  Op op;
  std::int32_t index = 0;  // variable index, or integer exponent of kPower
  std::vector<std::unique_ptr<Ast>> args;
  std::vector<Combine> combine;  // per argument of a sum or product
  std::vector<std::int32_t> combine_at;  // per argument: the text offset of its operator
  std::int32_t at = -1;          // the text offset of the operator or function name
  Constant constant{};           // kConstant only

  bool is_constant() const { return op == Op::kConstant; }
};
using AstPtr = std::unique_ptr<Ast>;

AstPtr make_leaf(Op op, std::int32_t index) {
  auto a = std::make_unique<Ast>();
  a->op = op;
  a->index = index;
  return a;
}

AstPtr make_constant(const Interval& enclosure, double value) {
  auto a = make_leaf(Op::kConstant, 0);
  a->constant = {enclosure, value};
  return a;
}

// A function applied directly to a variable: the candidates for Program::leaves.
using LeafKey = std::tuple<Op, std::int32_t, std::int32_t>;  // op, variable, exponent

// Negation is cheaper to redo than to share.
bool is_leaf_function(const Ast& a) {
  return a.args.size() == 1 && a.args[0]->op == Op::kVariable && a.op != Op::kNegate;
}

LeafKey leaf_key(const Ast& a) { return {a.op, a.args[0]->index, a.index}; }

struct LeafCounts {
  std::map<LeafKey, int> count;
  std::vector<LeafKey> order;  // of first occurrence
};

void count_leaves(const Ast& a, LeafCounts& leaves) {
  if (is_leaf_function(a)) {
    const LeafKey key = leaf_key(a);
    if (leaves.count[key]++ == 0) leaves.order.push_back(key);
  }
  for (const AstPtr& arg : a.args) count_leaves(*arg, leaves);
}

// Chooses the shared leaves, in order of first occurrence: those that occur more than once,
// and sin/cos pairs of one variable (one sincos call gives both).
std::map<LeafKey, std::int32_t> choose_leaves(const Ast& root, Program& p) {
  LeafCounts leaves;
  count_leaves(root, leaves);
  std::map<LeafKey, std::int32_t> slot;
  for (const LeafKey& key : leaves.order) {
    if (slot.count(key)) continue;
    const auto [op, variable, exponent] = key;
    const auto next = static_cast<std::int32_t>(p.leaves.size());
    const LeafKey sin_key{Op::kSin, variable, 0}, cos_key{Op::kCos, variable, 0};
    const bool pair = (op == Op::kSin || op == Op::kCos) && leaves.count.count(sin_key) &&
                      leaves.count.count(cos_key);
    if (pair && p.leaves.size() + 2 <= Program::kMaxLeaves) {
      p.leaves.push_back({Op::kSinCos, variable, 0});
      p.leaves.push_back({Op::kCos, variable, 0});
      slot[sin_key] = next;
      slot[cos_key] = next + 1;
    } else if (leaves.count[key] > 1 && p.leaves.size() < Program::kMaxLeaves) {
      p.leaves.push_back({op, variable, exponent});
      slot[key] = next;
    }
  }
  return slot;
}

std::int32_t emit(const Ast& a, const std::map<LeafKey, std::int32_t>& leaves, Program& p) {
  switch (a.op) {
    case Op::kConstant:
      p.constants.push_back(a.constant);
      p.nodes.push_back({Op::kConstant, static_cast<std::int32_t>(p.constants.size() - 1), 0});
      p.node_at.push_back(-1);
      break;
    case Op::kVariable:
      p.nodes.push_back({Op::kVariable, a.index, 0});
      p.node_at.push_back(-1);
      break;
    case Op::kSum:
    case Op::kProduct: {
      std::vector<Operand> operands;
      for (std::size_t i = 0; i < a.args.size(); ++i) {
        const Ast& arg = *a.args[i];
        if (arg.is_constant()) {
          p.constants.push_back(arg.constant);
          operands.push_back(
              {static_cast<std::int32_t>(p.constants.size() - 1), a.combine[i], true});
        } else {
          operands.push_back({emit(arg, leaves, p), a.combine[i], false});
        }
      }
      const auto first = static_cast<std::int32_t>(p.operands.size());
      p.operands.insert(p.operands.end(), operands.begin(), operands.end());
      p.operand_at.insert(p.operand_at.end(), a.combine_at.begin(), a.combine_at.end());
      p.nodes.push_back({a.op, first, static_cast<std::int32_t>(operands.size())});
      p.node_at.push_back(a.at);
      break;
    }
    default: {
      if (is_leaf_function(a)) {
        if (const auto it = leaves.find(leaf_key(a)); it != leaves.end()) {
          p.nodes.push_back({Op::kShared, it->second, 0});
          p.node_at.push_back(a.at);
          if (p.leaf_at[it->second] < 0) p.leaf_at[it->second] = a.at;
          break;
        }
      }
      const std::int32_t arg = emit(*a.args[0], leaves, p);
      p.nodes.push_back(Node{a.op, arg, a.index});
      p.node_at.push_back(a.at);
    }
  }
  return static_cast<std::int32_t>(p.nodes.size() - 1);
}

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& variables,
         const std::map<std::string, Interval>& parameters, const SourceLocation& where)
      : text_(text),
        variables_(variables),
        parameters_(parameters),
        where_(where),
        uses_variable_(variables.size(), false) {}

  Program run() {
    tokenize();
    if (peek().kind == Tok::kEnd)
      fail(0, "the expression is empty: write a number, a parameter or a formula");
    AstPtr root = expression();
    const Token& t = peek();
    if (t.kind == Tok::kRight)
      fail(t.begin, "')' at column " + std::to_string(column(t.begin)) +
                        " has no matching '(': remove it or add the '('");
    if (t.kind == Tok::kComma)
      fail(t.begin, "',' at column " + std::to_string(column(t.begin)) +
                        " is outside a function call: remove it");
    if (t.kind != Tok::kEnd)
      fail(t.begin, "unexpected " + describe(t) + " after a complete expression: insert an " +
                        "operator (" + kOperators + ") or remove it");
    Program p;
    const auto leaves = choose_leaves(*root, p);
    p.leaf_at.assign(p.leaves.size(), -1);
    emit(*root, leaves, p);
    p.uses_variable = uses_variable_;
    return p;
  }

 private:
  // ---- tokens -----------------------------------------------------------------------------

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_name_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  }

  void tokenize() {
    std::size_t i = 0;
    const std::size_t n = text_.size();
    auto digits = [&] {
      while (i < n && is_digit(text_[i])) ++i;
    };
    while (i < n) {
      const char c = text_[i];
      const std::size_t begin = i;
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++i;
        continue;
      }
      Tok kind;
      if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(text_[i + 1]))) {
        digits();
        if (i < n && text_[i] == '.') {
          ++i;
          digits();
        }
        if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
          std::size_t j = i + 1;
          if (j < n && (text_[j] == '+' || text_[j] == '-')) ++j;
          if (j >= n || !is_digit(text_[j]))
            fail(begin, "the number '" + std::string(text_.substr(begin, j - begin)) +
                            "' at column " + std::to_string(column(begin)) +
                            " has an exponent without digits: write e.g. 1.5e-3, or put an "
                            "operator between a number and a name");
          i = j;
          digits();
        }
        kind = Tok::kNumber;
      } else if (is_name_start(c)) {
        while (i < n && (is_name_start(text_[i]) || is_digit(text_[i]))) ++i;
        kind = Tok::kName;
      } else {
        ++i;
        switch (c) {
          case '+': kind = Tok::kPlus; break;
          case '-': kind = Tok::kMinus; break;
          case '/': kind = Tok::kSlash; break;
          case '^': kind = Tok::kPower; break;
          case '(': kind = Tok::kLeft; break;
          case ')': kind = Tok::kRight; break;
          case ',': kind = Tok::kComma; break;
          case '*':
            kind = Tok::kStar;
            if (i < n && text_[i] == '*') {
              ++i;
              kind = Tok::kPower;
            }
            break;
          default: fail(begin, unexpected_character(c));
        }
      }
      tokens_.push_back({kind, begin, i});
    }
    tokens_.push_back({Tok::kEnd, n, n});
  }

  static std::string unexpected_character(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80)
      return "unexpected non-ASCII character: names use ASCII letters, digits and '_' (write "
             "pi, not the Greek letter)";
    if (u < 0x20 || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", u);
      return std::string("unexpected control character ") + code + ": remove it";
    }
    return std::string("unexpected character '") + c + "': expressions are made of numbers, " +
           "names, " + kOperators + ", parentheses and function calls";
  }

  const Token& peek() const { return tokens_[next_]; }
  const Token& take() { return tokens_[next_ < tokens_.size() - 1 ? next_++ : next_]; }
  bool accept(Tok kind) {
    if (peek().kind != kind) return false;
    ++next_;
    return true;
  }
  std::string_view spelling(const Token& t) const { return text_.substr(t.begin, t.end - t.begin); }

  // ---- errors -----------------------------------------------------------------------------

  // Any non-ASCII byte is an error, so up to an error byte offsets and character columns agree.
  static int column(std::size_t offset) { return static_cast<int>(offset) + 1; }

  std::string describe(const Token& t) const {
    if (t.kind == Tok::kEnd) return "the end of the expression";
    std::string s(spelling(t));
    if (s.size() > 24) s = s.substr(0, 21) + "...";
    return "'" + s + "' at column " + std::to_string(column(t.begin));
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    SourceLocation at = where_;
    at.column = column(offset);
    at.column_in_context = true;
    throw InputError(at, message);
  }

  // ---- grammar ----------------------------------------------------------------------------

  struct NestingGuard {
    explicit NestingGuard(int& depth) : depth_(depth) { ++depth_; }
    ~NestingGuard() { --depth_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
    int& depth_;
  };

  // expr := term (('+'|'-') term)*   and   term := unary (('*'|'/') unary)*
  AstPtr expression() { return sum_or_product(Op::kSum); }

  AstPtr sum_or_product(Op op) {
    const bool sum = op == Op::kSum;
    AstPtr first = sum ? sum_or_product(Op::kProduct) : unary();
    const Tok join = sum ? Tok::kPlus : Tok::kStar, inverse = sum ? Tok::kMinus : Tok::kSlash;
    if (peek().kind != join && peek().kind != inverse) return first;
    std::vector<AstPtr> args;
    std::vector<Combine> combine;
    std::vector<std::size_t> at;  // where each argument's operator is
    const Combine plain = sum ? Combine::kAdd : Combine::kMultiply;
    args.push_back(std::move(first));
    combine.push_back(plain);
    at.push_back(0);
    while (peek().kind == join || peek().kind == inverse) {
      const Token& t = take();
      combine.push_back(t.kind == join ? plain : (sum ? Combine::kSubtract : Combine::kDivide));
      at.push_back(t.begin);
      args.push_back(sum ? sum_or_product(Op::kProduct) : unary());
    }
    return make_nary(op, std::move(args), std::move(combine), at);
  }

  // unary := ('-'|'+') unary | power
  AstPtr unary() {
    NestingGuard guard(depth_);
    if (depth_ > kMaxNesting)
      fail(peek().begin, "the expression nests more than " + std::to_string(kMaxNesting) +
                             " levels deep: simplify it");
    if (peek().kind == Tok::kMinus) {
      const std::size_t at = take().begin;
      return make_unary(Op::kNegate, unary(), 0, at);
    }
    if (accept(Tok::kPlus)) return unary();
    return power();
  }

  // power := atom (('^'|'**') unary)?
  AstPtr power() {
    AstPtr base = atom();
    if (peek().kind != Tok::kPower) return base;
    const std::size_t at = take().begin;
    return make_power(std::move(base), unary(), at);
  }

  AstPtr atom() {
    const Token& t = take();
    switch (t.kind) {
      case Tok::kNumber: return number(t);
      case Tok::kName: return peek().kind == Tok::kLeft ? call(t) : name(t);
      case Tok::kLeft: {
        AstPtr inner = expression();
        if (!accept(Tok::kRight))
          fail(peek().begin, "expected ')' to close the '(' at column " +
                                 std::to_string(column(t.begin)) + ", but found " +
                                 describe(peek()) + ": add the ')' or an operator");
        return inner;
      }
      case Tok::kEnd:
        fail(t.begin,
             "the expression ends where an operand is expected: complete it with a "
             "number, a name or a parenthesized expression");
      default:
        fail(t.begin, "expected a number, a name or '(' but found " + describe(t) +
                          ": an operand is missing");
    }
  }

  AstPtr number(const Token& t) {
    const std::string_view digits = spelling(t);
    try {
      return make_constant(Interval::from_decimal(digits), nearest_double(digits));
    } catch (const std::invalid_argument&) {
      fail(t.begin, "the number '" + std::string(digits) + "' at column " +
                        std::to_string(column(t.begin)) +
                        " is too large for a double (about 1.8e308 at most): change the units");
    }
  }

  AstPtr name(const Token& t) {
    const std::string_view s = spelling(t);
    int matches = 0;
    AstPtr result;
    for (std::size_t i = 0; i < variables_.size(); ++i) {
      if (variables_[i] != s) continue;
      ++matches;
      result = make_leaf(Op::kVariable, static_cast<std::int32_t>(i));
      uses_variable_[i] = true;
    }
    if (const auto p = parameters_.find(std::string(s)); p != parameters_.end()) {
      ++matches;
      TemporaryRounding nearest(FE_TONEAREST);  // the double is the midpoint rounded to nearest
      double mid = p->second.midpoint();
      fp_barrier(mid);
      result = make_constant(p->second, mid);
    }
    if (s == "pi") {
      ++matches;
      result = make_constant(Interval::pi(), nearest_double(kPiDigits));
    }
    if (matches > 1)
      fail(t.begin, "the name '" + std::string(s) + "' at column " +
                        std::to_string(column(t.begin)) +
                        " is ambiguous: it names more than one of the variables, the parameters "
                        "and the constant pi; rename one of them");
    if (matches == 1) return result;
    if (find_function(s))
      fail(t.begin, "'" + std::string(s) + "' at column " + std::to_string(column(t.begin)) +
                        " is a function: call it as " + std::string(s) + "(...)");
    fail(t.begin, "unknown name '" + std::string(s) + "' at column " +
                      std::to_string(column(t.begin)) + ": " + known_names(s));
  }

  std::string known_names(std::string_view unknown) const {
    std::vector<std::string> candidates(variables_.begin(), variables_.end());
    for (const auto& [p, value] : parameters_) candidates.push_back(p);
    candidates.push_back("pi");
    auto join = [](const std::vector<std::string>& names, std::size_t from, std::size_t to) {
      std::string s;
      for (std::size_t i = from; i < to; ++i) s += (i > from ? ", " : "") + names[i];
      return s;
    };
    const std::size_t nv = variables_.size(), np = parameters_.size();
    std::string s = "the known names are ";
    if (nv > 0) s += "the variables " + join(candidates, 0, nv) + "; ";
    if (np > 0) s += "the parameters " + join(candidates, nv, nv + np) + "; ";
    s += "the constant pi";
    const std::string lower = lowercase(unknown);
    std::size_t best = 3;  // suggest only near misses
    std::string suggestion;
    for (const std::string& c : candidates) {
      const std::size_t d = edit_distance(lower, lowercase(c));
      if (d < best && d < c.size()) best = d, suggestion = c;
    }
    if (!suggestion.empty()) s += " (did you mean '" + suggestion + "'?)";
    return s;
  }

  AstPtr call(const Token& t) {
    const std::string_view s = spelling(t);
    const Function* f = find_function(s);
    if (!f) {
      const bool is_value =
          std::find(variables_.begin(), variables_.end(), s) != variables_.end() ||
          parameters_.count(std::string(s)) || s == "pi";
      if (is_value)
        fail(t.begin, "'" + std::string(s) + "' at column " + std::to_string(column(t.begin)) +
                          " is not a function: write " + std::string(s) + " * (...) for a product");
      fail(t.begin, "unknown function '" + std::string(s) + "' at column " +
                        std::to_string(column(t.begin)) + ": the functions are " + function_list() +
                        " (powers are written x**y or x^y)");
    }
    const Token& open = take();
    std::vector<AstPtr> args;
    if (peek().kind != Tok::kRight) {
      args.push_back(expression());
      while (accept(Tok::kComma)) args.push_back(expression());
    }
    if (!accept(Tok::kRight))
      fail(peek().begin, "expected ')' to close the call of " + std::string(s) + " at column " +
                             std::to_string(column(open.begin)) + ", but found " +
                             describe(peek()) + ": add the ')' or an operator");
    if (args.size() != 1)
      fail(t.begin,
           std::string(s) + " at column " + std::to_string(column(t.begin)) +
               " takes exactly one argument, but " +
               (args.empty() ? std::string("none is") : std::to_string(args.size()) + " are") +
               " given: write " + std::string(s) + "(x)");
    return make_unary(f->op, std::move(args[0]), 0, t.begin);
  }

  // ---- building, with constant folding ----------------------------------------------------

  AstPtr make_unary(Op op, AstPtr arg, std::int32_t index, std::size_t at) {
    auto a = make_leaf(op, index);
    a->at = static_cast<std::int32_t>(at);
    a->args.push_back(std::move(arg));
    return a->args[0]->is_constant() ? fold(*a, at) : std::move(a);
  }

  // Leading constants are folded left to right, as evaluation would combine them; a constant
  // after a variable operand stays (folding it would reassociate).
  AstPtr make_nary(Op op, std::vector<AstPtr> args, std::vector<Combine> combine,
                   const std::vector<std::size_t>& at) {
    std::size_t k = 1;  // args[k] is the first argument not merged into args[0]
    for (; k < args.size() && args[0]->is_constant() && args[k]->is_constant(); ++k) {
      Ast pair;
      pair.op = op;
      pair.args.push_back(std::move(args[0]));
      pair.args.push_back(std::move(args[k]));
      pair.combine = {combine[0], combine[k]};
      args[0] = fold(pair, at[k]);
    }
    if (k == args.size() && args[0]->is_constant()) return std::move(args[0]);
    auto a = make_leaf(op, 0);
    a->args.push_back(std::move(args[0]));
    a->combine.push_back(combine[0]);
    a->combine_at.push_back(static_cast<std::int32_t>(at[0]));
    for (; k < args.size(); ++k) {
      a->args.push_back(std::move(args[k]));
      a->combine.push_back(combine[k]);
      a->combine_at.push_back(static_cast<std::int32_t>(at[k]));
    }
    return a;
  }

  AstPtr make_power(AstPtr base, AstPtr exponent, std::size_t at) {
    if (exponent->is_constant()) {
      const Interval& e = exponent->constant.enclosure;
      if (e.is_point() && std::floor(e.lower()) == e.lower()) {
        if (std::fabs(e.lower()) > INT_MAX)
          fail(at, "the exponent of the power at column " + std::to_string(column(at)) +
                       " is too large: an integer exponent must lie within +-2147483647");
        const auto n = static_cast<std::int32_t>(e.lower());
        // x**0 is 1 for every x, as in Python (Boost's pow gives empty on [0, 0]).
        if (n == 0) return make_constant(Interval(1.0), 1.0);
        if (n == 1) return base;
        return make_unary(n == 2 ? Op::kSquare : Op::kPower, std::move(base), n, at);
      }
    }
    if (base->is_constant() && !(base->constant.enclosure.lower() > 0.0))
      fail(at, "the power at column " + std::to_string(column(at)) +
                   " has a non-integer exponent and the base " +
                   to_string(base->constant.enclosure) +
                   ", which is not positive: a non-integer power x**y = exp(y*log(x)) needs "
                   "x > 0; write the exponent as an integer if that is what is meant");
    const std::vector<std::size_t> here = {at, at};
    std::vector<AstPtr> factors;
    factors.push_back(std::move(exponent));
    factors.push_back(make_unary(Op::kLog, std::move(base), 0, at));
    return make_unary(
        Op::kExp,
        make_nary(Op::kProduct, std::move(factors), {Combine::kMultiply, Combine::kMultiply}, here),
        0, at);
  }

  // `a` has only constant arguments: evaluates it with the evaluator itself (on a program of
  // constant nodes), so that the folded value is what evaluation would have produced.
  AstPtr fold(const Ast& a, std::size_t at) const {
    Program p;
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      p.constants.push_back(a.args[i]->constant);
      p.nodes.push_back({Op::kConstant, static_cast<std::int32_t>(i), 0});
      if (!a.combine.empty())
        p.operands.push_back({static_cast<std::int32_t>(i), a.combine[i], false});
    }
    const bool nary = a.op == Op::kSum || a.op == Op::kProduct;
    p.nodes.push_back({a.op, 0, nary ? static_cast<std::int32_t>(a.args.size()) : a.index});
    const auto root = static_cast<std::int32_t>(p.nodes.size() - 1);
    const Interval enclosure = p.eval<Interval>(root, {}, nullptr);
    double value;
    {
      TemporaryRounding nearest(FE_TONEAREST);
      value = p.eval<double>(root, {}, nullptr);
      fp_barrier(value);
    }
    if (!enclosure.is_finite() || !std::isfinite(value))
      fail(at, "the constant subexpression at column " + std::to_string(column(at)) +
                   " is not a finite number (it evaluates to " + to_string(enclosure) +
                   "): check the formula and the parameters for a division by zero, an "
                   "overflow or a function outside its domain");
    return make_constant(enclosure, value);
  }

  std::string_view text_;
  const std::vector<std::string>& variables_;
  const std::map<std::string, Interval>& parameters_;
  const SourceLocation& where_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int depth_ = 0;
  std::vector<bool> uses_variable_;
};

}  // namespace

Expression Expression::parse(std::string_view text, const std::vector<std::string>& variables,
                             const std::map<std::string, Interval>& parameters,
                             const SourceLocation& where) {
  RoundingScope upward;  // constant folding does interval arithmetic
  Expression e;
  e.program_ = std::make_shared<const Program>(Parser(text, variables, parameters, where).run());
  e.text_ = text;
  e.variable_names_ = variables;
  return e;
}

namespace {

using DomainViolation = Expression::DomainViolation;

// One partial operation's argument over a box: proven inside its domain, certainly outside it
// somewhere (over the whole box, so at every point of it), or neither.
enum class Inside { kYes, kNo, kUnknown };

struct Finding {
  Inside inside;
  std::string what;
  std::int32_t at;
};

Inside classify(bool proven_inside, bool certainly_outside) {
  return proven_inside ? Inside::kYes : certainly_outside ? Inside::kNo : Inside::kUnknown;
}

// The first partial operation that is not proven inside its domain over the box x (an Interval
// evaluation of every node in post-order), or nullopt.
std::optional<Finding> first_outside(const Program& p, std::span<const Interval> x) {
  const auto unary = [](Op op, const Interval& v, std::int32_t exponent) -> std::optional<std::pair<Inside, std::string>> {
    switch (op) {
      case Op::kSqrt:
        return std::pair{classify(v.lower() >= 0.0, v.upper() < 0.0), "sqrt of an argument that may be negative"};
      case Op::kLog:
        return std::pair{classify(v.lower() > 0.0, v.upper() <= 0.0),
                         "log (or a non-integer power x**y = exp(y*log(x))) of an argument that may be <= 0"};
      case Op::kPower:
        if (exponent >= 0) return std::nullopt;
        return std::pair{classify(!v.contains_zero(), v == Interval(0.0)), "a negative power of a value that may be 0"};
      case Op::kTan: {
        const Interval t = tan(v);
        return std::pair{classify(t.is_finite(), false), "tan of an argument that may reach a pole (pi/2 + k pi)"};
      }
      default: return std::nullopt;
    }
  };
  std::vector<Interval> leaf_values(p.leaves.size());
  for (std::size_t i = 0; i < p.leaves.size(); ++i) {
    const Node& leaf = p.leaves[i];
    const Interval& v = x[leaf.a];
    if (leaf.op == Op::kSinCos) {
      const SinCos sc = sincos(v);
      leaf_values[i] = sc.sin;
      leaf_values[++i] = sc.cos;
      continue;
    }
    if (const auto f = unary(leaf.op, v, leaf.b); f && f->first != Inside::kYes) return Finding{f->first, f->second, p.leaf_at[i]};
    leaf_values[i] = Program::apply(leaf.op, v, leaf.b);
  }
  std::vector<Interval> value(p.nodes.size());
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const Node& n = p.nodes[i];
    switch (n.op) {
      case Op::kConstant: value[i] = p.constants[n.a].enclosure; break;
      case Op::kVariable: value[i] = x[n.a]; break;
      case Op::kShared: value[i] = leaf_values[n.a]; break;
      case Op::kSum:
      case Op::kProduct: {
        Interval acc;
        for (std::int32_t k = 0; k < n.b; ++k) {
          const Operand& o = p.operands[n.a + k];
          const Interval& v = o.constant ? p.constants[o.index].enclosure : value[o.index];
          if (o.combine == Combine::kDivide && v.contains_zero())
            return Finding{v == Interval(0.0) ? Inside::kNo : Inside::kUnknown, "a division by a value that may be 0",
                           p.operand_at[n.a + k]};
          acc = k == 0 ? v : expression_detail::combine(o.combine, acc, v);
        }
        value[i] = acc;
        break;
      }
      default: {
        const Interval& v = value[n.a];
        if (const auto f = unary(n.op, v, n.b); f && f->first != Inside::kYes) return Finding{f->first, f->second, p.node_at[i]};
        value[i] = Program::apply(n.op, v, n.b);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Expression::DomainViolation> Expression::domain_violation(std::span<const Interval> box, int max_boxes) const {
  if (!program_ || box.size() != program_->uses_variable.size()) throw_bad_variables(box.size());
  const Program& p = *program_;
  std::vector<std::vector<Interval>> stack{std::vector<Interval>(box.begin(), box.end())};
  for (int boxes = 0; !stack.empty(); ++boxes) {
    std::vector<Interval> b = std::move(stack.back());
    stack.pop_back();
    const auto f = first_outside(p, b);
    if (!f) continue;
    const auto report = [&](const Finding& g, bool certain) {
      std::string where;
      for (std::size_t i = 0; i < b.size(); ++i)
        if (p.uses_variable[i]) where += (where.empty() ? "" : ", ") + variable_names_[i] + " in " + to_string(b[i]);
      return DomainViolation{g.what + (certain ? " (for sure where " : " (not proven otherwise where ") +
                                 (where.empty() ? std::string("the expression is evaluated") : where) + ")",
                             g.at + 1, certain};
    };
    if (f->inside == Inside::kNo) return report(*f, true);
    // Bisect the widest variable the expression uses; a box that cannot shrink stays unproven.
    int widest = -1;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (p.uses_variable[i] && b[i].lower() < b[i].midpoint() && b[i].midpoint() < b[i].upper() &&
          (widest < 0 || b[i].width() > b[widest].width()))
        widest = static_cast<int>(i);
    if (widest < 0 || boxes >= max_boxes) return report(*f, false);
    std::vector<Interval> right = b;
    const double m = b[widest].midpoint();
    b[widest] = Interval(b[widest].lower(), m);
    right[widest] = Interval(m, right[widest].upper());
    stack.push_back(std::move(right));
    stack.push_back(std::move(b));
  }
  return std::nullopt;
}

bool Expression::depends_on(int variable) const {
  return program_ && variable >= 0 &&
         static_cast<std::size_t>(variable) < program_->uses_variable.size() &&
         program_->uses_variable[variable];
}

void Expression::throw_bad_variables(std::size_t given) const {
  if (!program_) throw std::logic_error("fbv::Expression: evaluating an expression never parsed");
  throw std::invalid_argument("fbv::Expression '" + text_ + "': expects " +
                              std::to_string(program_->uses_variable.size()) +
                              " variable values, got " + std::to_string(given));
}

}  // namespace fbv
