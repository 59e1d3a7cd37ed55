// Stability regions: the enclosures of xi, psi and l against their plain values, the levels'
// claims checked at sampled points, monotonicity in the gains, the domain shrink, refusal for
// gains that do not certify, and the command end to end.
#include "fbv/region/region.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "fbv/exit_codes.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

// Constants shaped like a certified case (the quadratic part of l negative definite, the
// suspension softening away from rest), small enough that every search here is fast.
RegionConstants toy_constants() {
  RegionConstants c;
  c.alpha = Interval(0.5);
  c.conditions.lambda_max_H = Interval(2), c.lambda_min_H = 0.5;
  c.lambda_max_K = 60, c.lambda_max_B = 30;
  c.lambda_min_KPI = 20, c.lambda_min_KD = 10;
  c.lambda_min_KI = 5, c.lambda_max_KI = 5;
  c.m_tot_g = 10, c.max_norm_g = 3;
  c.conditions.k_g = Interval(2), c.k_C = 20, c.conditions.k_K = Interval(5), c.k_B = 2, c.conditions.k_x = Interval(0.1);
  c.floors = {{0.1, 50, 20}, {0.6, 40, 15}, {1.2, 30, 10}};
  c.passive_reach = 1.0;
  c.active_reach = 1.5;
  return c;
}

// Shaped like the certified rover (gains-certified.yaml on model-small-passive.yaml, rounded):
// lambda_min(H) ~ 2e-5 lambda_max(H), so psi is flat in the velocities and the sound search box
// is ~10^4 times wider in them than the origin ball; l < 0 on the whole box, so only the passive
// domain limits the level.
RegionConstants stiff_base_constants() {
  RegionConstants c;
  c.alpha = Interval(0.5);
  c.conditions.lambda_max_H = Interval(26.44), c.lambda_min_H = 5e-4;
  c.lambda_max_K = 6150, c.lambda_max_B = 1845;
  c.lambda_min_KPI = 35, c.lambda_min_KD = 16;
  c.lambda_min_KI = 25, c.lambda_max_KI = 25;
  c.m_tot_g = 258.7, c.max_norm_g = 10.3;
  c.conditions.k_g = Interval(13.04), c.k_C = 2.347, c.conditions.k_K = Interval(266.0), c.k_B = 118.2, c.conditions.k_x = Interval(0.0696);
  c.floors = {{0.0696, 129.5, 40.57}, {0.085, 128.7, 40.49}, {0.1001, 127.7, 40.39}};
  c.passive_reach = 0.0304;
  c.active_reach = 1.5707;
  return c;
}

// psi's position coefficients (on the floor of radius `floor_radius`): what psi is at a point
// with xd = alpha x~, where its velocity term vanishes.
double psi_passive_coefficient(const RegionConstants& c, const SuspensionFloor& f) {
  const double a = c.alpha.midpoint();
  return f.K_s - a * a * c.lambda_max_H() - c.k_g() + a * f.B_s;
}

RegionOptions fast() {
  RegionOptions o;
  o.max_cells = 60'000;
  return o;
}

std::mt19937_64& rng() {
  static std::mt19937_64 r(20260613);
  return r;
}
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

// A random cell inside [0, 1.3]^4 with ||x~_p|| <= 1 (the toy's passive reach), and a point of it.
struct CellAndPoint {
  NormBox cell;
  Norms point;
};
CellAndPoint random_cell() {
  double lo[4], hi[4], p[4];
  for (int i = 0; i < 4; ++i) {
    lo[i] = uniform(0, i == 0 ? 0.7 : 1.0);
    hi[i] = lo[i] + uniform(0, 0.3) * uniform(0, 1);
    p[i] = uniform(lo[i], hi[i]);
  }
  return {{Interval(lo[0], hi[0]), Interval(lo[1], hi[1]), Interval(lo[2], hi[2]), Interval(lo[3], hi[3])},
          {p[0], p[1], p[2], p[3]}};
}

TEST(Region, EnclosuresContainPointValues) {
  const RegionConstants c = toy_constants();
  const XiCoefficients paper = xi_paper_coefficients(c), sound = xi_sound_coefficients(c);
  for (int trial = 0; trial < 20000; ++trial) {
    const CellAndPoint s = random_cell();
    // Plain values in round-to-nearest, enclosures in upward mode.
    const double xp = xi(paper, s.point), xs = xi(sound, s.point), ps = psi(c, s.point), l = ell(c, s.point);
    RoundingScope rounding;
    EXPECT_TRUE(xi(paper, s.cell).contains(xp)) << trial;
    EXPECT_TRUE(xi(sound, s.cell).contains(xs)) << trial;
    // psi and l use the suspension floor of the cell's largest ||x~_p||, which is at most the
    // point's: only the side the proofs use must hold.
    EXPECT_LE(psi(c, s.cell).lower(), ps) << trial;
    EXPECT_GE(ell(c, s.cell).upper(), l) << trial;
    // The lower bound of V - V(x_d) is below the upper one.
    EXPECT_LE(ps, xs) << trial;
  }
}

// Every sampled point with psi below the sound level (and outside the origin ball) has l < 0,
// lies in the domain; likewise xi_paper and the paper's level in each slice.
TEST(Region, LevelsHoldAtSampledPoints) {
  const RegionConstants c = toy_constants();
  const OriginBall ball = origin_ball(c);
  ASSERT_GT(ball.radius, 0);
  const LevelResult sound = sound_level(c, fast());
  ASSERT_GT(sound.level, 0);

  const SearchBox box = search_box(c, std::nullopt, true);
  int checked = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const Norms n{uniform(0, box.extent[0]), uniform(0, box.extent[1]), uniform(0, box.extent[2] * 0.2),
                  uniform(0, box.extent[3] * 0.2)};
    if (!(psi(c, n) < sound.level)) continue;
    ++checked;
    EXPECT_LE(n.xp, c.passive_reach);
    if (std::hypot(std::hypot(n.xp, n.xa), std::hypot(n.vp, n.va)) > ball.radius) { EXPECT_LT(ell(c, n), 0.0); }
  }
  EXPECT_GT(checked, 100);
  const XiCoefficients paper = xi_paper_coefficients(c);
  for (Slice slice : {Slice::kActiveRest, Slice::kPassiveRest}) {
    const LevelResult level = paper_level(c, slice, fast());
    ASSERT_GT(level.level, 0) << to_string(slice);
    const SearchBox b = search_box(c, slice, false);
    for (int trial = 0; trial < 20000; ++trial) {
      const double x = uniform(0, slice == Slice::kActiveRest ? b.extent[0] : b.extent[1]);
      const double y = uniform(0, slice == Slice::kActiveRest ? b.extent[2] : b.extent[3]);
      const Norms n = slice == Slice::kActiveRest ? Norms{x, 0, y, 0} : Norms{0, x, 0, y};
      if (!(xi(paper, n) < level.level) || std::hypot(x, y) <= ball.radius) continue;
      EXPECT_LT(ell(c, n), 0.0) << to_string(slice) << " " << x << " " << y;
    }
  }
}

// The sound level is positive where it must be and never above a value psi takes on a face of
// the domain: with psi flat in the velocities the origin ball is ~60 bisections deep, and cells
// that are merely not resolved yet must not stop the search (a fixed depth of 28 and the "psi
// settled" rule used to stop it at level 0).
TEST(Region, SoundLevelOnAStiffBaseIsPositiveAndBelowTheFace) {
  const RegionConstants c = stiff_base_constants();
  const OriginBall ball = origin_ball(c);
  ASSERT_GT(ball.radius, 0);
  const double inner = inner_level(c, ball);
  EXPECT_GT(inner, 0);
  RegionOptions o;
  o.max_cells = 150'000;
  const LevelResult r = sound_level(c, o);
  EXPECT_EQ(r.inner, inner);
  EXPECT_GT(r.level, 1e3 * inner);  // the cell search gets well past the analytic floor
  // (reach, 0, alpha reach, 0) lies on the passive face, where no level may reach.
  const double face = 0.5 * psi_passive_coefficient(c, c.floors.back()) * c.passive_reach * c.passive_reach;
  EXPECT_LT(r.level, face);
  if (!r.budget_exhausted) {
    EXPECT_EQ(r.limited_by, Limit::kPassiveDomain);
    EXPECT_GT(r.level, 0.95 * face);
  }
}

// A budget too small to leave the origin's neighbourhood still gets the analytic floor.
TEST(Region, SoundLevelNeverBelowTheInnerLevel) {
  for (const RegionConstants& c : {toy_constants(), stiff_base_constants()}) {
    RegionOptions o;
    o.max_cells = 20;
    const LevelResult r = sound_level(c, o);
    EXPECT_GT(r.level, 0);
    EXPECT_EQ(r.level, r.inner);
    EXPECT_EQ(r.limited_by, Limit::kOriginBall);
  }
}

// {psi < inner_level} lies in the origin ball (the claim inner_level makes), and the bound is
// not far from the exact largest such c of psi's lower bound (det/trace loses at most 2x).
TEST(Region, InnerLevelKeepsTheSublevelSetInTheOriginBall) {
  for (const RegionConstants& c : {toy_constants(), stiff_base_constants()}) {
    const OriginBall ball = origin_ball(c);
    const double inner = inner_level(c, ball), a = c.alpha.midpoint();
    double q = c.lambda_min_KPI - a * a * c.lambda_max_H() - c.k_g() + a * c.lambda_min_KD;
    for (const auto& f : c.floors) q = std::fmin(q, psi_passive_coefficient(c, f));
    const double lam = c.lambda_min_H, t = q + lam * a * a + lam;
    const double exact_lambda_min = t / 2 - std::sqrt(t * t / 4 - q * lam);
    const double radius = std::fmin(ball.radius, c.passive_reach);
    EXPECT_LE(inner, radius * radius * exact_lambda_min / 2);
    EXPECT_GE(inner, radius * radius * exact_lambda_min / 4);
    const double x_max = 2 * std::sqrt(2 * inner / q), v_max = a * x_max + 2 * std::sqrt(2 * inner / lam);
    int inside = 0;
    for (int trial = 0; trial < 100000; ++trial) {
      const Norms n{uniform(0, x_max), uniform(0, x_max), uniform(0, v_max), uniform(0, v_max)};
      if (!(psi(c, n) < inner)) continue;
      ++inside;
      EXPECT_LT(std::hypot(std::hypot(n.xp, n.xa), std::hypot(n.vp, n.va)), ball.radius);
    }
    EXPECT_GT(inside, 100);
  }
}

// No inner level without a proven lambda_min(H) > 0: psi then bounds no velocity.
TEST(Region, NoInnerLevelWithoutLambdaMinH) {
  RegionConstants c = stiff_base_constants();
  c.lambda_min_H = -1e-3;
  EXPECT_EQ(inner_level(c, origin_ball(c)), 0);
}

// The (x~_p, xd_p) block of l is negative definite; on a thin cell reaching xd_p = 0 (the one
// that stopped the search at level 0 on the rover) its enclosure must show it.
TEST(Region, EllIsProvenNegativeOnCellsReachingZeroVelocity) {
  const RegionConstants c = stiff_base_constants();
  RoundingScope rounding;
  const NormBox cell{Interval(6.0e-4, 6.01e-4), Interval(0.0, 4.8e-5), Interval(0.0, 0.0105), Interval(0.0, 0.021)};
  EXPECT_LT(ell(c, cell).upper(), 0.0);
}

// Cells drawn as "l > 0 not excluded" are exactly where l could be >= 0: no cell is missing
// a sampled point with l >= 0.
TEST(Region, UnprovenCellsCoverEveryPointWithNonNegativeEll) {
  const RegionConstants c = toy_constants();
  const double x_max = 1.0, y_max = 3.0;
  const auto cells = ell_unproven_cells(c, Slice::kActiveRest, x_max, y_max, 6);
  ASSERT_FALSE(cells.empty());
  int positive = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double x = uniform(0, x_max), y = uniform(0, y_max);
    if (ell(c, Norms{x, 0, y, 0}) < 0) continue;
    ++positive;
    bool covered = false;
    for (const auto& k : cells) covered = covered || (k[0] <= x && x <= k[1] && k[2] <= y && y <= k[3]);
    EXPECT_TRUE(covered) << x << " " << y;
  }
  EXPECT_GT(positive, 0);
}

// More damping or stiffness in the arm's gains shrinks {l >= 0} and raises psi: the levels may
// not fall (the paper's 2-D levels up to the search's resolution; the 4-norm search may stop at
// its cell budget, so only its ends are compared).
TEST(Region, LevelsGrowWithTheGains) {
  RegionConstants c = toy_constants();
  auto with_damping = [&c](double kd) {
    c.lambda_min_KD = kd;
    c.lambda_min_KPI = 2 * kd;
    return c;
  };
  double previous = 0;
  for (double kd : {6.0, 10.0, 20.0, 40.0}) {
    const double paper = paper_level(with_damping(kd), Slice::kPassiveRest, fast()).level;
    EXPECT_GE(paper, previous * (1 - 1e-2)) << kd;
    previous = paper;
  }
  const double soft = sound_level(with_damping(6.0), fast()).level, stiff = sound_level(with_damping(40.0), fast()).level;
  EXPECT_GT(soft, 0);
  EXPECT_GE(stiff, soft);
}

TEST(Region, TinyDomainShrinksTheLevel) {
  RegionConstants c = toy_constants();
  const LevelResult wide = sound_level(c, fast());
  c.passive_reach = 0.01;
  const LevelResult tiny = sound_level(c, fast());
  EXPECT_EQ(tiny.limited_by, Limit::kPassiveDomain);
  EXPECT_LT(tiny.level, wide.level);
  EXPECT_GT(tiny.level, 0);
  const LevelResult paper = paper_level(c, Slice::kActiveRest, fast());
  EXPECT_EQ(paper.limited_by, Limit::kPassiveDomain);
  // The region's extent along ||x~_p|| then fits the domain.
  const NormRectangle r = rectangle(xi_paper_coefficients(c), paper.level, {true, false, true, false});
  EXPECT_LE(r.extent.xp, 0.01 * (1 + 1e-9));
}

TEST(Region, NoOriginBallWithoutDamping) {
  RegionConstants c = toy_constants();
  c.lambda_min_KD = 0.5;  // below alpha lambda_max(H): (47) fails, l is not negative definite
  EXPECT_EQ(origin_ball(c).radius, 0);
  const LevelResult r = sound_level(c, fast());
  EXPECT_EQ(r.level, 0);
  EXPECT_EQ(r.limited_by, Limit::kOrigin);
}

TEST(Region, InsideRegion) {
  RegionResult r;
  r.constants = toy_constants();
  r.n_passive = 2;
  r.xi_sound = xi_sound_coefficients(r.constants);
  r.sound = sound_level(r.constants, fast());
  r.guaranteed = true;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  Eigen::VectorXd small(4), fast_state(4);
  small << 1e-3, 0, 2e-3, 0;
  fast_state << 0, 0, 0, 1e3;
  EXPECT_TRUE(inside_region(r, zero, zero));
  EXPECT_TRUE(inside_region(r, small, zero));
  EXPECT_FALSE(inside_region(r, zero, fast_state));
  EXPECT_FALSE(inside_region(r, zero, zero, r.sound.level));  // the integral term alone fills it
  // The inscribed box is inside, its corner included.
  const NormRectangle box = rectangle(r.xi_sound, r.sound.level, {true, true, true, true});
  Eigen::VectorXd xt(4), xd(4);
  xt << box.inscribed.xp, 0, box.inscribed.xa, 0;
  xd << 0, box.inscribed.vp, 0, box.inscribed.va;
  EXPECT_TRUE(inside_region(r, xt, xd));
  // Beyond a norm's extent, with everything else at rest, is outside.
  Eigen::VectorXd beyond = Eigen::VectorXd::Zero(4);
  beyond[0] = box.extent.xp * 1.001;
  EXPECT_FALSE(inside_region(r, beyond, zero));
  r.guaranteed = false;
  EXPECT_FALSE(inside_region(r, zero, zero));
}

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// The planar model with the paper's Table I gains: (46) fails, so the tool computes the
// levels but refuses to call the region guaranteed, exits 1 and shades nothing green.
TEST(RegionCli, NotCertifiedGainsAreRefusedEndToEnd) {
  const ScratchDir dir;
  const auto out = dir.path() / "out";
  const std::string command = quoted(FBV_BINARY) + " region " + quoted(shipped_model("planar/gains-paper.yaml")) +
                              " --time-limit 0.3 --quiet --out " + quoted(out) + " > " +
                              quoted(dir.path() / "stdout.txt") + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kNotCertified);
  std::ifstream stdout_file(dir.path() / "stdout.txt");
  const std::string text((std::istreambuf_iterator<char>(stdout_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("NOT GUARANTEED"), std::string::npos) << text;
  const auto j = nlohmann::json::parse(std::ifstream(out / "region.json"));
  EXPECT_FALSE(j["guaranteed"].get<bool>());
  ASSERT_EQ(j["slices"].size(), 2u);
  for (const auto& s : j["slices"]) {
    EXPECT_FALSE(s["proven"].get<bool>());
    const std::string stem = "region-" + s["slice"].get<std::string>();
    ASSERT_TRUE(std::filesystem::exists(out / (stem + ".svg")));
    EXPECT_TRUE(std::filesystem::exists(out / (stem + ".csv")));
    std::ifstream svg(out / (stem + ".svg"));
    const std::string figure((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_EQ(figure.find("guaranteed: xi_sound"), std::string::npos);
    EXPECT_NE(figure.find("NOT guaranteed"), std::string::npos);
  }
  for (const char* key : {"xi_sound", "xi_paper", "constants", "sound", "n_passive"}) EXPECT_TRUE(j.contains(key)) << key;
}

}  // namespace
}  // namespace fbv::test
