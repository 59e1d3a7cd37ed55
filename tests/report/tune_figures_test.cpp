#include "fbv/report/tune_figures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "conditions/example_constants.hpp"

namespace fbv {
namespace {

ConditionConstants constants() { return test::enclosed_constants(); }

std::vector<std::vector<double>> read_csv(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(TuneFigures, BothFiguresMarkTheChosenPoint) {
  const Tuning t = tune(constants(), {0.5, 25.0, 0.1});
  const auto figures = tune_figures(constants(), t);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_NE(figures[0].svg.find("chosen: alpha = 0.5, K_D = " + t.K_D.text), std::string::npos);
  EXPECT_NE(figures[1].svg.find("chosen: alpha = 0.5, K_I = 25, K_P = " + t.K_P.text), std::string::npos);
  for (const auto& f : figures) {
    EXPECT_NE(f.svg.find("<circle"), std::string::npos);
    EXPECT_NE(f.svg.find(f.title), std::string::npos);
  }
  EXPECT_NE(figures[1].svg.find("<path"), std::string::npos) << "contour lines";
}

// The CSV files hold exactly what is plotted: the K_D curve over the proven alpha range and the
// K_P bound on the contoured grid, each value the upper side of the bound tune uses.
TEST(TuneFigures, CsvColumnsAreThePlottedBounds) {
  const ConditionConstants c = constants();
  const Tuning t = tune(c, {});
  const auto dir = std::filesystem::temp_directory_path() / ("fbv-tune-figures-" + std::to_string(::getpid()));
  write_tune_figures(c, t, dir);
  const TuneFigureData d = tune_figure_data(c, t);

  std::string header;
  const auto kd = read_csv(dir / "tune-kd.csv", header);
  EXPECT_EQ(header, "alpha,K_D_bound");
  ASSERT_EQ(kd.size(), d.alpha.size());
  for (std::size_t i = 0; i < kd.size(); ++i) {
    EXPECT_GT(kd[i][0], t.range.lower.lower());
    EXPECT_LT(kd[i][0], t.range.upper.upper());
    EXPECT_EQ(kd[i][1], d.K_D_bound[i]);
    EXPECT_EQ(kd[i][1], gain_bounds(c, Interval(kd[i][0]), t.k_I.value).K_D.upper());
  }
  const auto kp = read_csv(dir / "tune-kp.csv", header);
  EXPECT_EQ(header, "alpha,k_I,K_P_bound");
  ASSERT_EQ(kp.size(), d.K_P_bound.z.size());
  for (std::size_t i = 0; i < kp.size(); ++i)
    EXPECT_EQ(kp[i][2], gain_bounds(c, Interval(kp[i][0]), Interval(kp[i][1])).K_P.upper()) << i;
  for (const char* svg : {"tune-kd.svg", "tune-kp.svg"}) EXPECT_TRUE(std::filesystem::exists(dir / svg));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fbv
