// Expression language of the model file: grammar and Python precedence, decimal enclosure,
// error reporting, robustness on garbage, and soundness of Interval / Dual evaluation against
// point evaluation, on the rover's suspension entries and on random expressions.
#include "fbv/model/expression.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

using fbv::Dual;
using fbv::Expression;
using fbv::InputError;
using fbv::Interval;
using fbv::RoundingScope;
using Params = std::map<std::string, Interval>;

const std::vector<std::string> kXyz = {"x", "y", "z"};
const fbv::SourceLocation kWhere{"model.yaml", 12, 0, "suspension.stiffness[0][1]"};

Expression parse(std::string_view text, const Params& params = {},
                 const std::vector<std::string>& variables = kXyz) {
  return Expression::parse(text, variables, params, kWhere);
}

double at(const Expression& e, std::vector<double> x = {0.0, 0.0, 0.0}) {
  return e.evaluate<double>(x);
}

Interval on(const Expression& e, std::vector<Interval> x) {
  RoundingScope upward;
  return e.evaluate<Interval>(x);
}

bool same(const Interval& a, double lo, double hi) { return a.lower() == lo && a.upper() == hi; }

// ---- grammar ----------------------------------------------------------------------------

TEST(ExpressionGrammar, FollowsPythonPrecedence) {
  EXPECT_EQ(at(parse("-x**2"), {3, 0, 0}), -9.0);
  EXPECT_EQ(at(parse("-2**2")), -4.0);
  EXPECT_EQ(at(parse("(-2)**2")), 4.0);
  EXPECT_EQ(at(parse("2**3**2")), 512.0);
  EXPECT_EQ(at(parse("2^3^2")), 512.0);
  EXPECT_EQ(at(parse("2**-1")), 0.5);
  EXPECT_EQ(at(parse("2 ** -x ** 2"), {1, 0, 0}), 0.5);
  EXPECT_EQ(at(parse("x - y - z"), {1, 2, 3}), -4.0);
  EXPECT_EQ(at(parse("x / y / z"), {8, 2, 2}), 2.0);
  EXPECT_EQ(at(parse("1 + 2 * 3")), 7.0);
  EXPECT_EQ(at(parse("(1 + 2) * 3")), 9.0);
  EXPECT_EQ(at(parse("2 * -x"), {4, 0, 0}), -8.0);
  EXPECT_EQ(at(parse("--x"), {4, 0, 0}), 4.0);
  EXPECT_EQ(at(parse("+-+x"), {4, 0, 0}), -4.0);
  EXPECT_EQ(at(parse("x*-y**2"), {2, 3, 0}), -18.0);
  EXPECT_EQ(at(parse(" \tx\n+\r1 "), {4, 0, 0}), 5.0);
  EXPECT_EQ(at(parse("1 - x * y + z / 2 - 3"), {2, 3, 4}), -6.0);
}

TEST(ExpressionGrammar, NumbersFunctionsAndPi) {
  EXPECT_EQ(at(parse("1.5e-3")), 1.5e-3);
  EXPECT_EQ(at(parse(".5 + 5. + 2E+2 + 1e1")), 215.5);
  EXPECT_EQ(at(parse("pi")), 3.141592653589793);
  EXPECT_NEAR(at(parse("sin(x)**2 + cos(x)**2"), {0.7, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(at(parse("tan(pi / 4)")), 1.0, 1e-15);
  EXPECT_EQ(at(parse("sqrt(16) + abs(-x) + exp(0) + log(1)"), {-2, 0, 0}), 7.0);
  EXPECT_NEAR(at(parse("exp(log(x))"), {3, 0, 0}), 3.0, 1e-15);
  EXPECT_NEAR(at(parse("x ** y"), {2, 0.5, 0}), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(at(parse("x ** 1.5"), {4, 0, 0}), 8.0, 1e-14);
  EXPECT_EQ(at(parse("x ** 0"), {0, 0, 0}), 1.0);
  EXPECT_EQ(at(parse("x ** 1"), {7, 0, 0}), 7.0);
  EXPECT_TRUE(std::isnan(at(parse("x ** 0.5"), {-1, 0, 0})));  // documented: needs x > 0
}

TEST(ExpressionGrammar, DoubleEvaluationIsPlainDoubleArithmetic) {
  EXPECT_EQ(at(parse("0.1 + 0.2")), 0.1 + 0.2);
  EXPECT_EQ(at(parse("x * 0.1 / 3"), {7, 0, 0}), 7 * 0.1 / 3);
}

TEST(ExpressionGrammar, DependsOnAndText) {
  const Expression e = parse("x * 0 + z ** 0");
  EXPECT_TRUE(e.depends_on(0));
  EXPECT_FALSE(e.depends_on(1));
  EXPECT_TRUE(e.depends_on(2));  // occurs, although z**0 is 1
  EXPECT_FALSE(e.depends_on(3));
  EXPECT_FALSE(e.depends_on(-1));
  EXPECT_EQ(e.text(), "x * 0 + z ** 0");
  EXPECT_FALSE(parse("pi * 2").depends_on(0));
}

TEST(ExpressionGrammar, MisuseOfEvaluateIsAProgrammingError) {
  std::vector<double> two = {1.0, 2.0};
  EXPECT_THROW(parse("x").evaluate<double>(two), std::invalid_argument);
  EXPECT_THROW(Expression().evaluate<double>(two), std::logic_error);
  EXPECT_FALSE(Expression().depends_on(0));
  std::vector<Interval> box = {Interval(1, 2), Interval(3), Interval(0)};
  EXPECT_THROW(parse("x * y").evaluate<Interval>(box), fbv::RoundingError);  // no RoundingScope
}

TEST(ExpressionGrammar, ParsingRestoresTheRoundingMode) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  (void)parse("0.1 * x + sin(0.3)");
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  EXPECT_THROW(parse("1 / 0"), InputError);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

// ---- enclosures -------------------------------------------------------------------------

TEST(ExpressionEnclosure, DecimalsAreEnclosedIntegersExact) {
  const Interval tenth = on(parse("0.1"), {0, 0, 0});
  EXPECT_EQ(tenth.lower(), fbv::next_down(tenth.upper()));
  EXPECT_TRUE(tenth.contains(0.1));
  EXPECT_TRUE(on(parse("576"), {0, 0, 0}).is_point());
  EXPECT_TRUE(same(on(parse("-8 * x"), {Interval(1), 0, 0}), -8.0, -8.0));
  const Interval sum = on(parse("0.1 + 0.2"), {0, 0, 0});
  EXPECT_TRUE(sum.contains(0.1 + 0.2));
  EXPECT_TRUE(sum.contains(fbv::next_down(0.1 + 0.2)));  // the real 0.3 lies below 0.1 + 0.2
  EXPECT_FALSE(on(parse("0.1 * x"), {1, 0, 0}).is_point());
  EXPECT_TRUE(on(parse("pi"), {0, 0, 0}).contains(Interval::pi()));
}

TEST(ExpressionEnclosure, IntegerPowersAreTight) {
  const std::vector<Interval> box = {Interval(-1, 2), Interval(1, 2), Interval(0)};
  EXPECT_TRUE(same(on(parse("x**2"), box), 0, 4));
  EXPECT_TRUE(same(on(parse("x**(1+1)"), box), 0, 4));
  EXPECT_TRUE(same(on(parse("x**2.0"), box), 0, 4));
  EXPECT_TRUE(same(on(parse("x**4"), box), 0, 16));
  EXPECT_TRUE(same(on(parse("x**3"), box), -1, 8));
  EXPECT_TRUE(same(on(parse("x*x"), box), -2, 4));  // what the power avoids
  EXPECT_TRUE(same(on(parse("y**-2"), box), 0.25, 1));
  EXPECT_TRUE(same(on(parse("x**0"), box), 1, 1));
  EXPECT_TRUE(on(parse("y**0.5"), box).contains(Interval(1, std::sqrt(2.0))));
}

TEST(ExpressionEnclosure, ParametersMayBeIntervals) {
  const Params p = {{"k", Interval(1, 2)}, {"c", Interval::from_decimal("0.3")}};
  const Expression e = parse("k * x + c", p);
  EXPECT_TRUE(on(e, {1, 0, 0}).contains(Interval(1.3, 2.3)));
  EXPECT_EQ(at(e, {1, 0, 0}), 1.5 + 0.3);  // the midpoint of k, the double nearest 0.3
  EXPECT_TRUE(on(parse("k - k", p), {0, 0, 0}).contains(Interval(-1, 1)));  // folded as written
}

TEST(ExpressionEnclosure, ConstantsAreConstantDuals) {
  const Expression e = parse("8 * k", {{"k", Interval::from_decimal("767")}});
  RoundingScope upward;
  using DynamicDual = Dual<Interval, Eigen::Dynamic>;
  std::vector<DynamicDual> x = {DynamicDual::variable(Interval(1), 0, 3),
                                DynamicDual::variable(Interval(2), 1, 3),
                                DynamicDual::variable(Interval(3), 2, 3)};
  const DynamicDual d = e.evaluate<DynamicDual>(x);
  EXPECT_TRUE(d.is_constant());
  EXPECT_TRUE(same(d.value(), 6136, 6136));
  using FixedDual = Dual<Interval, 3>;
  std::vector<FixedDual> x3 = {FixedDual::variable(Interval(1), 0)};
  x3.resize(3);
  EXPECT_TRUE(e.evaluate<FixedDual>(x3).gradient().isZero());
}

TEST(ExpressionEnclosure, GradientsOfEveryScalarAgree) {
  const Expression e = parse("sin(x) * y**3 - exp(z / 2) + sqrt(abs(x)) * log(y) + tan(z)");
  const double p[3] = {0.3, 1.7, -0.4};
  std::vector<Dual<double, 3>> d3;
  std::vector<Dual<double, Eigen::Dynamic>> dn;
  for (int i = 0; i < 3; ++i) {
    d3.push_back(Dual<double, 3>::variable(p[i], i));
    dn.push_back(Dual<double, Eigen::Dynamic>::variable(p[i], i, 3));
  }
  const auto f3 = e.evaluate<Dual<double, 3>>(d3);
  const auto fn = e.evaluate<Dual<double, Eigen::Dynamic>>(dn);
  const double expected[3] = {
      std::cos(0.3) * std::pow(1.7, 3) + std::log(1.7) / (2 * std::sqrt(0.3)),
      3 * std::sin(0.3) * 1.7 * 1.7 + std::sqrt(0.3) / 1.7,
      -0.5 * std::exp(-0.2) + 1 / std::pow(std::cos(-0.4), 2)};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f3.gradient()[i], expected[i], 1e-13);
    EXPECT_EQ(fn.gradient()[i], f3.gradient()[i]);
  }
  RoundingScope upward;
  std::vector<Dual<Interval, Eigen::Dynamic>> in;
  for (int i = 0; i < 3; ++i)
    in.push_back(Dual<Interval, Eigen::Dynamic>::variable(Interval(p[i]), i, 3));
  const auto fi = e.evaluate<Dual<Interval, Eigen::Dynamic>>(in);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fi.gradient()[i].contains(f3.gradient()[i]));
}

TEST(ExpressionEnclosure, RepeatedFunctionsOfAVariableGiveTheSameResults) {
  // sin and cos of one variable come from one sincos call; repeated powers are computed once.
  const Expression e = parse("sin(x) * cos(x) + x**3 * x**3 - cos(x) + sin(y)");
  RoundingScope upward;
  const Interval x(0.2, 0.9), y(-2, 1);
  std::vector<Interval> box = {x, y, Interval(0)};
  const Interval direct =
      fbv::sin(x) * fbv::cos(x) + fbv::pow(x, 3) * fbv::pow(x, 3) - fbv::cos(x) + fbv::sin(y);
  EXPECT_EQ(e.evaluate<Interval>(box), direct);
}

TEST(ExpressionEnclosure, MoreRepeatedFunctionsThanSharedSlots) {
  std::string text = "0";
  double expected = 0;
  for (int n = 2; n <= 30; ++n) {
    text +=
        " + x**" + std::to_string(n) + " - y**" + std::to_string(n) + " * x**" + std::to_string(n);
    expected = expected + std::pow(1.1, n) - std::pow(0.9, n) * std::pow(1.1, n);
  }
  text += " + sin(x) + cos(x) + sin(y) * cos(y)";
  expected = expected + std::sin(1.1) + std::cos(1.1) + std::sin(0.9) * std::cos(0.9);
  const Expression e = parse(text);
  EXPECT_EQ(at(e, {1.1, 0.9, 0}), expected);
  const Interval enclosure = on(e, {1.1, 0.9, 0});
  EXPECT_TRUE(enclosure.contains(expected));
  EXPECT_LT(enclosure.width(), 1e-10);
}

TEST(ExpressionEnclosure, NestedDualsGiveSecondDerivatives) {
  using Inner = Dual<double, 2>;
  using Outer = Dual<Inner, 2>;
  const Expression e = parse("x**3 * y + 2.5 * sin(x) - 0.5");
  std::vector<Outer> v = {Outer::variable(Inner::variable(0.3, 0), 0),
                          Outer::variable(Inner::variable(1.7, 1), 1), Outer()};
  const Outer f = e.evaluate<Outer>(v);
  EXPECT_NEAR(f.value().value(), 0.027 * 1.7 + 2.5 * std::sin(0.3) - 0.5, 1e-15);
  EXPECT_NEAR(f.gradient()[0].gradient()[0], 6 * 0.3 * 1.7 - 2.5 * std::sin(0.3), 1e-14);
  EXPECT_NEAR(f.gradient()[0].gradient()[1], 3 * 0.09, 1e-15);
  EXPECT_NEAR(f.gradient()[1].gradient()[1], 0.0, 1e-15);
}

// ---- errors -----------------------------------------------------------------------------

struct BadInput {
  const char* text;
  int column;
  const char* says;
};

class ExpressionError : public testing::TestWithParam<BadInput> {};

TEST_P(ExpressionError, IsAnInputErrorAtTheOffendingColumn) {
  const BadInput& bad = GetParam();
  const Params params = {{"k_spring_lin", Interval(767)}, {"H", Interval::from_decimal("0.01")}};
  const std::vector<std::string> variables = {"z", "qRoll", "qPitch"};
  try {
    (void)Expression::parse(bad.text, variables, params, kWhere);
    ADD_FAILURE() << "accepted: " << bad.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().column, bad.column) << e.what();
    EXPECT_EQ(e.where().file, kWhere.file);
    EXPECT_EQ(e.where().line, kWhere.line);
    EXPECT_EQ(e.where().context, kWhere.context);
    EXPECT_NE(std::string(e.what()).find(bad.says), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("model.yaml:12:"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ExpressionError,
    testing::Values(
        BadInput{"", 1, "empty"}, BadInput{"  \t", 1, "empty"},
        BadInput{"qRoll +", 8, "ends where an operand is expected"},
        BadInput{"qRoll + * H", 9, "expected a number, a name or '(' but found '*'"},
        BadInput{"qRoll H", 7, "unexpected 'H' at column 7 after a complete expression"},
        BadInput{"qRoll)", 6, "no matching '('"},
        BadInput{"(qRoll + (H)", 13, "expected ')' to close the '(' at column 1"},
        BadInput{"2 * qroll", 5, "did you mean 'qRoll'?"},
        BadInput{"2 * foo", 5, "the variables z, qRoll, qPitch; the parameters H, k_spring_lin"},
        BadInput{"sinh(qRoll)", 1, "the functions are sin, cos, tan, sqrt, exp, log, abs"},
        BadInput{"1 + sin(qRoll, qPitch)", 5, "exactly one argument, but 2 are given"},
        BadInput{"sin()", 1, "none is given"},
        BadInput{"sin(qRoll", 10, "expected ')' to close the call of sin"},
        BadInput{"H * sin", 5, "is a function: call it as sin(...)"},
        BadInput{"qRoll(2)", 1, "is not a function: write qRoll * (...)"},
        BadInput{"3 + 1e999", 5, "too large for a double"},
        BadInput{"2 * 1e+", 5, "exponent without digits"},
        BadInput{"2qRoll", 2, "unexpected 'qRoll'"},
        BadInput{"H # qRoll", 3, "unexpected character '#'"},
        BadInput{"H * \x01", 5, "control character 0x01"}, BadInput{"2 * \xcf\x80", 5, "non-ASCII"},
        BadInput{"qRoll ** 1e10", 7, "integer exponent must lie within"},
        BadInput{"qRoll + 1 / (H - H)", 11, "not a finite number"},
        BadInput{"qRoll + log(0)", 9, "not a finite number"},
        BadInput{"(-8) ** (1/3) * qRoll", 6, "needs x > 0"},
        BadInput{"qRoll, qPitch", 6, "outside a function call"},
        BadInput{"qRoll // 2", 8, "found '/'"}));

TEST(ExpressionErrors, NamesThatMeanTwoThingsAreRejected) {
  EXPECT_THROW(parse("x + 1", {{"x", Interval(1)}}), InputError);
  EXPECT_THROW(parse("pi", {{"pi", Interval(3)}}), InputError);
  EXPECT_THROW(Expression::parse("a", {"a", "a"}, {}, kWhere), InputError);
}

TEST(ExpressionErrors, DeepNestingIsRefusedNotACrash) {
  const std::string deep = std::string(100000, '(') + "x" + std::string(100000, ')');
  EXPECT_THROW(parse(deep), InputError);
  EXPECT_THROW(parse(std::string(100000, '-') + "x"), InputError);
  std::string tower = "x";
  for (int i = 0; i < 100000; ++i) tower += "**x";
  EXPECT_THROW(parse(tower), InputError);
  // A long flat sum is not nesting: it becomes one node.
  std::string sum = "x";
  for (int i = 0; i < 100000; ++i) sum += " + x";
  EXPECT_EQ(at(parse(sum), {1, 0, 0}), 100001.0);
  // The deepest trees the nesting limit allows evaluate within the stack.
  std::string powers = "x";
  for (int i = 0; i < 190; ++i) powers = "(" + powers + " + x)**y * x";
  const Expression deepest = parse(powers);
  RoundingScope upward;
  using DynamicDual = Dual<Interval, Eigen::Dynamic>;
  std::vector<DynamicDual> box = {DynamicDual::variable(Interval(0.5, 0.6), 0, 3),
                                  DynamicDual::variable(Interval(0.9, 1.0), 1, 3),
                                  DynamicDual(Interval(0))};
  EXPECT_GT(deepest.evaluate<DynamicDual>(box).value().upper(), 0.0);
  // 150 levels are fine.
  EXPECT_EQ(at(parse(std::string(150, '(') + "x" + std::string(150, ')')), {2, 0, 0}), 2.0);
}

// ---- the rover's suspension model ---------------------------------------------------------

struct RoverModel {
  std::vector<std::string> coordinates;
  Params parameters;
  std::map<std::string, double> value;  // nearest doubles, for the hand-written entries
  std::vector<std::string> entries;     // stiffness then damping, row-major
  std::vector<std::string> names;
};

std::filesystem::path rover_file() {
  std::vector<std::filesystem::path> roots = {
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path()};
  if (const char* dir = std::getenv("FBV_SOURCE_DIR")) roots.insert(roots.begin(), dir);
  for (const auto& root : roots)
    if (std::filesystem::exists(root / "models/rover/suspension_8legs.yaml")) return root / "models/rover/suspension_8legs.yaml";
  return {};
}

const RoverModel& rover() {
  static const RoverModel model = [] {
    RoverModel m;
    const std::filesystem::path file = rover_file();
    if (file.empty()) return m;
    const YAML::Node root = YAML::LoadFile(file.string());
    for (const auto& c : root["coordinates"]) m.coordinates.push_back(c.as<std::string>());
    for (const auto& p : root["parameters"]) {
      const auto name = p.first.as<std::string>(), text = p.second.as<std::string>();
      m.parameters[name] = Interval::from_decimal(text);
      m.value[name] = std::strtod(text.c_str(), nullptr);
    }
    for (const char* matrix : {"stiffness", "damping"})
      for (std::size_t i = 0; i < root[matrix].size(); ++i)
        for (std::size_t j = 0; j < root[matrix][i].size(); ++j) {
          m.entries.push_back(root[matrix][i][j].as<std::string>());
          m.names.push_back(std::string(matrix) + "[" + std::to_string(i) + "][" +
                            std::to_string(j) + "]");
        }
    return m;
  }();
  return model;
}

std::vector<Expression> rover_expressions() {
  std::vector<Expression> out;
  for (std::size_t k = 0; k < rover().entries.size(); ++k)
    out.push_back(Expression::parse(rover().entries[k], rover().coordinates, rover().parameters,
                                    {"suspension_8legs.yaml", 0, 0, rover().names[k]}));
  return out;
}

#define REQUIRE_ROVER()                                                                     \
  do {                                                                                      \
    if (rover().entries.empty())                                                            \
      FAIL() << "models/rover/suspension_8legs.yaml not found under FBV_SOURCE_DIR or the " \
                "source tree";                                                              \
  } while (false)

TEST(ExpressionRover, EveryEntryParsesAndMatchesHandWrittenFormulas) {
  REQUIRE_ROVER();
  ASSERT_EQ(rover().coordinates, (std::vector<std::string>{"z", "qRoll", "qPitch"}));
  ASSERT_EQ(rover().entries.size(), 18u);
  const std::vector<Expression> e = rover_expressions();
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_FALSE(e[k].depends_on(0)) << rover().names[k];  // the file: "do not depend on z"
    EXPECT_EQ(e[k].text(), rover().entries[k]);
  }
  auto v = [](const char* name) { return rover().value.at(name); };
  const double H = v("H"), k = v("k_spring_lin"), Lf = v("Lf"), L = v("L"), n = v("n"), B = v("B"),
               b = v("b_damper"), Ln = v("Ln_lin");
  for (const auto& [r, p] : {std::pair{0.1, -0.2}, {-0.35, 0.05}, {0.6, 0.45}, {0.0, 0.0}}) {
    const std::vector<double> x = {0.02, r, p};
    const double p2 = p * p, r2 = r * r;
    const double k01 = 0.006944444 * H * k * r *
                       (576 + 12 * p2 * p2 + 12 * p2 * r2 - 48 * r2 - p2 * (144 + p2 * r2));
    const double k20 =
        -8 * k *
        (Lf * std::cos(p) - H * std::sin(p) * std::cos(r) - 1.5 * L * std::cos(p) / (n - 1));
    const double b11 =
        2 * b * std::cos(p) * (B * B - (B * B - 4 * H * H) * std::pow(std::sin(r), 2));
    const double k11 = 1.446759e-05 * k * (138240 * B * B - 552960 * H * Ln - 552960 * H * H);
    const auto near = [](double a, double ref) {
      return std::fabs(a - ref) <= 1e-12 * (1 + std::fabs(ref));
    };
    EXPECT_TRUE(near(e[1].evaluate<double>(x), k01)) << e[1].evaluate<double>(x) << " vs " << k01;
    EXPECT_TRUE(near(e[6].evaluate<double>(x), k20)) << e[6].evaluate<double>(x) << " vs " << k20;
    EXPECT_TRUE(near(e[9 + 4].evaluate<double>(x), b11))
        << e[13].evaluate<double>(x) << " vs " << b11;
    EXPECT_EQ(e[0].evaluate<double>(x), 8 * k);
    EXPECT_EQ(e[9].evaluate<double>(x), 8 * b);
    // stiffness[1][1]: its terms without qRoll and qPitch.
    if (r == 0.0 && p == 0.0) {
      EXPECT_TRUE(near(e[4].evaluate<double>(x), k11)) << e[4].evaluate<double>(x) << " vs " << k11;
    }
  }
}

// ---- soundness ----------------------------------------------------------------------------

// Checks, on `boxes` random boxes and `points` random points in each, that the Interval value
// encloses the double value and the Dual<Interval, 3> value and gradient enclose Dual<double, 3>
// at the point. Counts the finite point values checked in `checked`.
void check_enclosures(const std::vector<Expression>& exprs, int boxes, int points, double spread,
                      std::mt19937_64& rng, long& checked) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Interval> box(3);
  std::vector<Dual<Interval, 3>> dual_box(3);
  std::vector<double> x(3);
  std::vector<Dual<double, 3>> dual_x(3);
  std::vector<Interval> value(exprs.size());
  std::vector<Dual<Interval, 3>> dual_value(exprs.size());
  for (int b = 0; b < boxes; ++b) {
    for (int i = 0; i < 3; ++i) {
      const double c = spread * (2 * unit(rng) - 1);
      const double r = unit(rng) < 0.1 ? 0.0 : spread * std::pow(10.0, -6 * unit(rng));
      box[i] = Interval(c - r, c + r);
    }
    {
      RoundingScope upward;
      for (int i = 0; i < 3; ++i) dual_box[i] = Dual<Interval, 3>::variable(box[i], i);
      for (std::size_t k = 0; k < exprs.size(); ++k) {
        value[k] = exprs[k].evaluate<Interval>(box);
        dual_value[k] = exprs[k].evaluate<Dual<Interval, 3>>(dual_box);
      }
    }
    for (int p = 0; p < points; ++p) {
      for (int i = 0; i < 3; ++i) {
        const double t = unit(rng);
        x[i] = std::fmin(
            std::fmax(box[i].lower() + t * (box[i].upper() - box[i].lower()), box[i].lower()),
            box[i].upper());
        dual_x[i] = Dual<double, 3>::variable(x[i], i);
      }
      for (std::size_t k = 0; k < exprs.size(); ++k) {
        const double f = exprs[k].evaluate<double>(x);
        if (!std::isfinite(f)) continue;
        ++checked;
        ASSERT_TRUE(value[k].contains(f)) << exprs[k].text() << " at " << x[0] << ", " << x[1]
                                          << ", " << x[2] << ": " << f << " not in " << value[k];
        const Dual<double, 3> d = exprs[k].evaluate<Dual<double, 3>>(dual_x);
        ASSERT_TRUE(dual_value[k].value().contains(d.value())) << exprs[k].text();
        for (int i = 0; i < 3; ++i)
          if (std::isfinite(d.gradient()[i])) {
            ASSERT_TRUE(dual_value[k].gradient()[i].contains(d.gradient()[i]))
                << exprs[k].text() << " d/dx" << i << " at " << x[0] << ", " << x[1] << ", " << x[2]
                << ": " << d.gradient()[i] << " not in " << dual_value[k].gradient()[i];
          }
      }
    }
  }
}

TEST(ExpressionSoundness, RoverEntriesEncloseTheirPointValues) {
  REQUIRE_ROVER();
  std::mt19937_64 rng(20240611);
  long checked = 0;
  check_enclosures(rover_expressions(), 1000, 100, 0.6, rng, checked);
  EXPECT_EQ(checked, 1000L * 100 * 18);
}

// Random expressions over x, y, z, an interval parameter a and a point parameter b.
class RandomExpression {
 public:
  explicit RandomExpression(std::mt19937_64& rng) : rng_(rng) {}

  std::string operator()(int depth) {
    if (depth == 0 || pick(5) == 0) return leaf();
    switch (pick(10)) {
      case 0: return "(" + (*this)(depth - 1) + " + " + (*this)(depth - 1) + ")";
      case 1: return "(" + (*this)(depth - 1) + " - " + (*this)(depth - 1) + ")";
      case 2: return (*this)(depth - 1) + " * " + (*this)(depth - 1);
      case 3: return "(" + (*this)(depth - 1) + ") / (" + (*this)(depth - 1) + ")";
      case 4: return "-" + (*this)(depth - 1);
      case 5: return "(" + (*this)(depth - 1) + ")**" + std::to_string(int(pick(8)) - 3);
      case 6: return "abs(" + (*this)(depth - 1) + ") ** " + (pick(2) ? "0.5" : "y");
      default: {
        static const char* f[] = {"sin", "cos", "tan", "sqrt", "exp", "log", "abs"};
        return std::string(f[pick(7)]) + "(" + (*this)(depth - 1) + ")";
      }
    }
  }

 private:
  unsigned pick(unsigned n) { return std::uniform_int_distribution<unsigned>(0, n - 1)(rng_); }
  std::string leaf() {
    static const char* leaves[] = {"x", "y",  "z",   "x", "y",      "z",  "a",
                                   "b", "pi", "0.1", "3", "1.7e-1", "2.5"};
    return leaves[pick(13)];
  }
  std::mt19937_64& rng_;
};

TEST(ExpressionSoundness, RandomExpressionsEncloseTheirPointValues) {
  std::mt19937_64 rng(7);
  RandomExpression generate(rng);
  const Params params = {{"a", Interval(0.5, 0.625)}, {"b", Interval::from_decimal("-1.3")}};
  std::vector<Expression> exprs;
  while (exprs.size() < 100) {
    try {
      const Expression e = parse(generate(5), params);
      if (e.depends_on(0) || e.depends_on(1) || e.depends_on(2)) exprs.push_back(e);
    } catch (const InputError&) {
      // a constant subexpression outside its domain (log(b), 1/(b-b)): refused, as it should be
    }
  }
  long checked = 0;
  for (const Expression& e : exprs) check_enclosures({e}, 10, 100, 2.0, rng, checked);
  EXPECT_GT(checked, 100L * 10 * 100 / 2);  // most points are in the domain
}

// ---- robustness -------------------------------------------------------------------------

// Parses `text`: it must either succeed (then evaluate without error) or throw InputError with
// a column inside the text or just past it.
void parse_or_input_error(const std::string& text) {
  try {
    const Expression e = parse(text, {{"H", Interval(0.01)},
                                      {"k", Interval(1, 2)},
                                      {"a", Interval(0.5, 0.625)},
                                      {"b", Interval(-1.3)}});
    std::vector<double> x = {0.3, -0.2, 1.1};
    (void)e.evaluate<double>(x);
    RoundingScope upward;
    std::vector<Interval> box = {Interval(-1, 1), Interval(0.5, 2), Interval(-3, -2)};
    (void)e.evaluate<Interval>(box);
  } catch (const InputError& e) {
    ASSERT_GE(e.where().column, 1) << text;
    ASSERT_LE(e.where().column, static_cast<int>(text.size()) + 1) << text;
  }
}

TEST(ExpressionRobustness, RandomBytesAndTokenSoup) {
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 40);
  for (int i = 0; i < 3000; ++i) {
    std::string s(length(rng), ' ');
    for (char& c : s) c = static_cast<char>(byte(rng));
    parse_or_input_error(s);
  }
  static const char* tokens[] = {"x", "y", "z",   "H",   "k", "pi", "sin", "sqrt",  "log", "q",
                                 "(", ")", "**",  "^",   "*", "/",  "+",   "-",     ",",   " ",
                                 "1", "0", "0.5", "1e3", "e", ".",  "2",   "1e999", "9"};
  std::uniform_int_distribution<int> token(0, std::size(tokens) - 1);
  for (int i = 0; i < 20000; ++i) {
    std::string s;
    for (int n = length(rng); n > 0; --n) s += tokens[token(rng)];
    parse_or_input_error(s);
  }
}

TEST(ExpressionRobustness, MutatedRandomExpressions) {
  std::mt19937_64 rng(11);
  RandomExpression generate(rng);
  static const char* inserts[] = {"(", ")", "**", "*", "-", ",", "1e999", "0", "q", "sin", " "};
  std::uniform_int_distribution<int> insert(0, std::size(inserts) - 1), mutations(0, 2);
  for (int i = 0; i < 3000; ++i) {
    std::string s = generate(4);
    for (int m = mutations(rng); m > 0 && !s.empty(); --m) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
      if (rng() % 2)
        s.erase(at, 1 + rng() % 3);
      else
        s.insert(at, inserts[insert(rng)]);
    }
    parse_or_input_error(s);
  }
}

TEST(ExpressionRobustness, TruncatedAndMutatedRoverEntries) {
  REQUIRE_ROVER();
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  for (const std::string& entry : rover().entries) {
    std::uniform_int_distribution<std::size_t> position(0, entry.size() - 1);
    const std::size_t step = std::max<std::size_t>(1, entry.size() / 300);
    for (std::size_t n = 0; n <= entry.size(); n += step) parse_or_input_error(entry.substr(0, n));
    for (int i = 0; i < 100; ++i) {
      std::string s = entry;
      s[position(rng)] = static_cast<char>(byte(rng));
      s.erase(position(rng), 1);
      parse_or_input_error(s);
    }
  }
}

}  // namespace
