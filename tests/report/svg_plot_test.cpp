#include "fbv/report/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

namespace fbv::svg {
namespace {

Grid sampled(double (*f)(double, double), int n, Range r) {
  Grid g;
  for (int i = 0; i < n; ++i) g.x.push_back(r.lo + (r.hi - r.lo) * i / (n - 1));
  g.y = g.x;
  for (double y : g.y)
    for (double x : g.x) g.z.push_back(f(x, y));
  return g;
}

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTenAndStayInRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3), w(1e-3, 1e3);
  for (int k = 0; k < 2000; ++k) {
    const double lo = u(rng), hi = lo + w(rng);
    const auto t = nice_ticks({lo, hi});
    ASSERT_GE(t.size(), 2u) << lo << " " << hi;
    ASSERT_LE(t.size(), 13u);
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
        << step;
    EXPECT_GE(t.front(), lo - 1e-9 * step);
    EXPECT_LE(t.back(), hi + 1e-9 * step);
  }
}

TEST(ContourSegments, CircleLevelLiesOnTheCircleWithinTheGridResolution) {
  const Grid g = sampled([](double x, double y) { return x * x + y * y; }, 81, {-2, 2});
  const auto segments = contour_segments(g, 1.0);
  ASSERT_GT(segments.size(), 40u);
  double length = 0;
  for (const auto& s : segments) {
    EXPECT_NEAR(std::hypot(s.x0, s.y0), 1.0, 2e-3);
    EXPECT_NEAR(std::hypot(s.x1, s.y1), 1.0, 2e-3);
    length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  }
  EXPECT_NEAR(length, 2 * M_PI, 1e-2);  // one closed curve, no piece missing or doubled
}

TEST(ContourSegments, SaddleCellsFollowTheCentreValue) {
  // z = x*y on one cell with corners (+-1, +-1): the centre is 0 and the level 0.5 keeps the
  // positive corners (0 and 2) apart, so each segment cuts one of them off.
  const Grid g{{-1, 1}, {-1, 1}, {1, -1, -1, 1}};  // rows j outer: z(-1,-1)=1, z(1,-1)=-1, ...
  const auto segments = contour_segments(g, 0.5);
  ASSERT_EQ(segments.size(), 2u);
  for (const auto& s : segments) {
    // Both ends of a segment lie next to the same positive corner.
    const double cx = (s.x0 + s.x1) / 2, cy = (s.y0 + s.y1) / 2;
    EXPECT_GT(cx * cy, 0) << cx << " " << cy;
  }
}

TEST(ContourSegments, NonFiniteCellsAreLeftOut) {
  Grid g = sampled([](double x, double y) { return x + y; }, 3, {0, 1});
  for (double& v : g.z) v = NAN;
  EXPECT_TRUE(contour_segments(g, 1.0).empty());
}

TEST(Plot, RendersEscapedTextAndEveryElement) {
  Plot p("a < b & \"c\"", "x", "y", {0, 1}, {0, 1});
  p.line({0, 1}, {0, 1}, Style{}, "curve <1>");
  p.rectangle({0.2, 0.4}, {0.2, 0.4}, Style{"none", 0, "#8c8", 0.5});
  p.marker(0.5, 0.5, "chosen", Style{});
  const std::string s = p.render();
  EXPECT_NE(s.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(s.find("curve &lt;1&gt;"), std::string::npos);
  EXPECT_NE(s.find("<polyline"), std::string::npos);
  EXPECT_NE(s.find("<rect x="), std::string::npos);
  EXPECT_NE(s.find("<circle"), std::string::npos);
  EXPECT_EQ(s.find("a < b"), std::string::npos);
  EXPECT_EQ(s.rfind("</svg>"), s.size() - 7);
}

// A long legend line (the region figures' "guaranteed: xi_sound < ..." entries) moves the
// legend left so that the line, at 6.6 px per character, ends inside the figure's width.
TEST(Plot, LegendLinesEndInsideTheFigure) {
  for (const std::string& text : {std::string("short"), std::string("guaranteed: xi_sound below 0.0612345 and some more words")}) {
    Plot p("t", "x", "y", {0, 1}, {0, 1});
    p.line({0, 1}, {0, 1}, Style{}, text);
    const std::string s = p.render();
    const std::size_t at = s.find(">" + text + "<");
    ASSERT_NE(at, std::string::npos);
    const std::size_t x = s.rfind("<text x=\"", at);
    const double start = std::stod(s.substr(x + 9));
    EXPECT_LE(start + 6.6 * static_cast<double>(text.size()), 640.0) << text;
    EXPECT_GE(start, 72.0) << text;
  }
}

TEST(WriteCsv, ShortColumnsLeaveEmptyCellsAndValuesRoundTrip) {
  const auto file = std::filesystem::temp_directory_path() / ("fbv-csv-" + std::to_string(::getpid()) + ".csv");
  write_csv(file, {"a", "b"}, {{0.1, 1.0 / 3}, {2.5}});
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(file);
  std::string header, row1, row2;
  std::getline(text, header);
  std::getline(text, row1);
  std::getline(text, row2);
  EXPECT_EQ(header, "a,b");
  EXPECT_EQ(std::stod(row1.substr(0, row1.find(','))), 0.1);
  EXPECT_EQ(row1.substr(row1.find(',') + 1), "2.5");
  EXPECT_EQ(std::stod(row2.substr(0, row2.find(','))), 1.0 / 3);
  EXPECT_EQ(row2.back(), ',');
}

}  // namespace
}  // namespace fbv::svg
