// Exact oracle for Interval::from_decimal: 10^6 random decimal strings (short and long
// mantissas up to 800 digits, exponents across the whole range, the subnormal range, around
// DBL_MAX, exact decimal expansions of doubles and of midpoints between adjacent doubles, and
// just above/below them) against mpfr_set_str with directed rounding. The result must enclose
// the decimal and be the optimal pair [RD(v), RU(v)]; strings beyond DBL_MAX must be refused.
// Malformed strings (a fixed list and random mutations) must be refused with
// std::invalid_argument; acceptance is decided by an independent regular expression.
#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

#include "oracle.hpp"

namespace oracle {
namespace {

constexpr std::size_t kCases = 1'000'000;

std::string digits(Gen& g, int n, bool leading_nonzero) {
  std::string s;
  s.reserve(n);
  for (int i = 0; i < n; ++i)
    s += static_cast<char>('0' + (i == 0 && leading_nonzero ? g.integer(1, 9) : g.integer(0, 9)));
  return s;
}

// mantissa digits m, with a decimal point inserted at a random place (or none), sign and
// exponent (the exponent is corrected for the point so the value is 0.m * 10^e10 + shift).
std::string assemble(Gen& g, const std::string& m, long e10) {
  std::string s;
  if (g.chance(0.3)) s += g.chance(0.5) ? '-' : '+';
  const int point = g.integer(0, static_cast<int>(m.size()));  // digits before the point
  if (g.chance(0.15)) s += std::string(g.integer(1, 3), '0');   // leading zeros
  s += m.substr(0, point);
  if (point < static_cast<int>(m.size()) || g.chance(0.1)) s += '.';
  s += m.substr(point);
  const long e = e10 - point;  // value = 0.m * 10^e10 = m[0..point).m[point..] * 10^(e10-point)
  if (e != 0 || g.chance(0.2)) {
    s += g.chance(0.5) ? 'e' : 'E';
    if (e >= 0 && g.chance(0.3)) s += '+';
    if (e < 0) s += '-';
    if (g.chance(0.1)) s += '0';
    s += std::to_string(std::labs(e));
  }
  return s;
}

// The exact decimal expansion of a dyadic v > 0 (<= 800 significant digits suffice for every
// double and every midpoint between adjacent doubles), possibly nudged just below or above.
std::string exact_decimal(Gen& g, mpfr_srcptr v) {
  mpfr_exp_t e10;
  char* raw = mpfr_get_str(nullptr, &e10, 10, 800, v, MPFR_RNDN);
  std::string m(raw);  // v > 0: no sign
  mpfr_free_str(raw);
  while (m.size() > 1 && m.back() == '0') m.pop_back();
  switch (g.integer(0, 2)) {
    case 0: break;                       // exact
    case 1: m += "0000000001"; break;    // just above in magnitude
    default:                             // just below in magnitude (last digit is nonzero)
      if (m.back() != '0') {
        m.back() = static_cast<char>(m.back() - 1);
        m += "9999999999";
      }
  }
  return assemble(g, m, e10);  // with a random sign
}

std::string random_decimal(Gen& g, Real& scratch) {
  switch (g.integer(0, 19)) {
    case 0:
    case 1:
    case 2:
    case 3:
    case 4:
    case 5: return assemble(g, digits(g, g.integer(1, 20), g.chance(0.9)), g.integer(-30, 30));
    case 6:
    case 7: return assemble(g, digits(g, g.integer(17, 60), true), g.integer(-320, 310));
    case 8: return assemble(g, digits(g, g.integer(100, 800), true), g.integer(-340, 310));
    case 9:
    case 10:  // subnormal range and below
      return assemble(g, digits(g, g.integer(1, 30), true), g.integer(-330, -300));
    case 11: {  // around DBL_MAX = 1.7976931348623157081...e308 (above it must be refused)
      std::string m = "17976931348623157";
      m += g.chance(0.5) ? digits(g, g.integer(0, 30), false) : "";
      if (g.chance(0.3)) m[g.integer(10, 16)] = static_cast<char>('0' + g.integer(0, 9));
      return assemble(g, m, 309);
    }
    case 12:
    case 13:
    case 14: {  // a double or the midpoint to its successor, exactly
      const double d = std::fabs(g.chance(0.5) ? g.any_finite() : g.arith());
      mpfr_set_d(scratch, d, MPFR_RNDN);
      if (g.chance(0.7) && d < kMax) {  // midpoint (d + next(d)) / 2 is exact at 256 bits
        mpfr_add_d(scratch, scratch, Gen::step(d, 1), MPFR_RNDN);
        mpfr_div_2ui(scratch, scratch, 1, MPFR_RNDN);
      }
      if (mpfr_zero_p(scratch)) return "0";
      return exact_decimal(g, scratch);
    }
    case 15: {  // simple ones people write
      static const char* v[] = {"0.1", "0", "-0", "+0.0", "9.81", "1", "0.5", ".5", "5.", "1e0",
                                "1E+3", "1e-3", "3.14159", "0.000001", "100", "2.5e-1", "-7.25",
                                "0.3333333333333333333333333333", "1e-7", "6.02214076e23"};
      return v[g.integer(0, std::size(v) - 1)];
    }
    case 16: return assemble(g, digits(g, g.integer(1, 5), g.chance(0.5)), g.chance(0.5) ? -99999 : 99999);
    case 17: return assemble(g, std::string(g.integer(1, 40), '0'), g.integer(-400, 400));  // zero
    case 18:
      return assemble(g, digits(g, g.integer(1, 17), true), g.integer(-400, 400));
    default: return assemble(g, "1", g.integer(-325, 310));  // powers of ten
  }
}

// The grammar, independently of fbverify: [+-] digits [. digits] [(e|E) [+-] digits], with at
// least one mantissa digit. Used for short strings only (std::regex recurses per character).
bool well_formed(const std::string& s) {
  static const std::regex re(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  return std::regex_match(s, re);
}

// One decimal against MPFR: exact RD and RU at 256 bits, enclosure, optimality, refusal of
// values beyond DBL_MAX (and only of those).
template <class What>
void check_decimal(const std::string& text, Range& j, Stats& s, What&& what) {
  const bool parsed = mpfr_set_str(j.lo(), text.c_str(), 10, MPFR_RNDD) == 0 &&
                      mpfr_set_str(j.hi(), text.c_str(), 10, MPFR_RNDU) == 0;
  if (!parsed) {
    ++s.checks;
    s.violation("oracle could not parse " + what());
    return;
  }
  // |v| > DBL_MAX  <=>  RU(v) > DBL_MAX or RD(v) < -DBL_MAX (exact decision).
  const bool too_large = mpfr_cmp_d(j.hi(), kMax) > 0 || mpfr_cmp_d(j.lo(), -kMax) < 0;
  const int mode = std::fegetround();
  try {
    const Interval r = Interval::from_decimal(text);
    s.result(r);
    if (std::fegetround() != mode) {
      s.violation("rounding mode not restored by from_decimal(" + what() + ")");
    }
    if (too_large) {
      ++s.checks;
      s.violation("accepted beyond DBL_MAX " + what() + " as " + hex(r));
    } else if (s.enclose(r, j, what)) {
      s.tight(r, j, 0, what);
    }
  } catch (const std::invalid_argument&) {
    ++s.checks;
    if (!too_large) {
      s.violation("refused valid decimal " + what());
    }
  }
}

// Malformed variants: a character inserted, deleted or replaced from a hostile alphabet.
std::string mutate(Gen& g, std::string s) {
  static const char alphabet[] = "0123456789+-.eE xX,_naifINF\t\n";
  const int edits = g.integer(1, 2);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : g.integer(0, static_cast<int>(s.size()) - 1);
    const char c = alphabet[g.integer(0, sizeof alphabet - 2)];
    switch (g.integer(0, 2)) {
      case 0: s.insert(s.begin() + std::min(at + g.integer(0, 1), s.size()), c); break;
      case 1:
        if (!s.empty()) s.erase(at, 1);
        break;
      default:
        if (!s.empty()) s[at] = c;
    }
  }
  return s;
}

void check_decimals(Gen& g, std::size_t n, Stats& s) {
  Range j(kPrec);
  Real scratch(kPrec);
  for (std::size_t i = 0; i < n; ++i) {
    ++s.cases;
    const std::string text = nearest([&] { return random_decimal(g, scratch); });
    nearest([&] { check_decimal(text, j, s, [&] { return "\"" + text + "\""; }); });
    if (g.chance(0.05) && text.size() <= 40) {  // and a mutation of it
      const std::string bad = mutate(g, text);
      const auto what = [&] { return "\"" + bad + "\""; };
      if (well_formed(bad)) {
        nearest([&] { check_decimal(bad, j, s, what); });
      } else {
        ++s.checks;
        try {
          const Interval r = Interval::from_decimal(bad);
          s.violation("accepted malformed " + what() + " as " + hex(r));
        } catch (const std::invalid_argument&) {
        }
      }
    }
  }
}

}  // namespace

std::vector<NamedCheck> decimal_checks() { return {{"from_decimal", check_decimals}}; }

TEST(IntervalDecimalOracle, RandomDecimals) {
  expect_clean("from_decimal", run_chunks(0x3001, kCases, check_decimals), kCases);
}

TEST(IntervalDecimalOracle, RefusesMalformed) {
  const char* bad[] = {"1e",  ".",    "0x10", "nan",  "inf",   "1,5",  " 1",  "1 ",   "",
                       "+",   "-",    "e5",   "1e+",  "1e-",   "--1",  "+-1", "1.2.3", "1e5.5",
                       "0x1p3", "infinity", "NaN", "INF", "1_000", "\t1", "1\n", ".e1", "+.e1",
                       "1d5", "1f",  "1e1e1", "1..", "..1", "e", "E1", "-.", "1e 5", "1 e5",
                       "\xd9\xa1", "1e--5", "0b101"};
  for (const char* t : bad) {
    EXPECT_FALSE(well_formed(t)) << "test list: \"" << t << "\"";
    EXPECT_THROW((void)Interval::from_decimal(t), std::invalid_argument) << "\"" << t << "\"";
  }
  EXPECT_THROW((void)Interval::from_decimal("1e309"), std::invalid_argument);
  EXPECT_THROW((void)Interval::from_decimal("-1.7976931348623158e308"), std::invalid_argument);
  // An embedded NUL must not truncate the text to a valid prefix.
  EXPECT_THROW((void)Interval::from_decimal(std::string_view("1\0" "5", 3)), std::invalid_argument);
}

TEST(IntervalDecimalOracle, KnownEnclosures) {
  const Interval tenth = Interval::from_decimal("0.1");
  EXPECT_EQ(tenth.lower(), 0x1.9999999999999p-4);
  EXPECT_EQ(tenth.upper(), 0x1.999999999999ap-4);
  EXPECT_EQ(Interval::from_decimal("0.5"), Interval(0.5));  // exact: a point
  const Interval below_min = Interval::from_decimal("1e-400");
  EXPECT_EQ(below_min.lower(), 0.0);
  EXPECT_EQ(below_min.upper(), kTrueMin);
  const Interval half_min = Interval::from_decimal(
      "2.4703282292062327208828439643411068618252990130716238221279284125033775363510437593264991818"
      "0810e-324");  // a hair below denorm_min / 2
  EXPECT_EQ(half_min.lower(), 0.0);
  EXPECT_EQ(half_min.upper(), kTrueMin);
  EXPECT_EQ(Interval::from_decimal("1.7976931348623157e308").lower(), Gen::step(kMax, -1));
  EXPECT_EQ(Interval::from_decimal("1.7976931348623157e308").upper(), kMax);
  const Interval neg = Interval::from_decimal("-9.81");
  EXPECT_LT(neg.lower(), neg.upper());
  EXPECT_TRUE(neg.contains(-9.81));
}

}  // namespace oracle
