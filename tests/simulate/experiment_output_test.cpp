// What `simulate` writes of the step experiment: the JSON has one move per scenario with every
// active joint and the settings it was run with; each CSV has the header of the model's
// coordinates and one row per kept state whose errors are the state minus the move's reference;
// a CSV folder that does not exist is bad input naming it, with no file written.
#include "fbv/simulate/experiment_output.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "fbv/io/input_error.hpp"
#include "simulate/planar_loop.hpp"

namespace fbv::test {
namespace {

struct TwoMoves : PlanarLoop {
  std::vector<Scenario> scenarios = step_scenarios(robot, controller, 2, 1);
  std::vector<ScenarioResult> results =
      run_scenarios(robot, MujocoModel(robot), controller, scenarios, {.time_step = 2e-4, .duration = 0.05}, 10);
  ExperimentSummary summary = summarize(robot, results);
};

TEST(ExperimentOutput, JsonHasEveryMoveAndJointAndTheSettings) {
  const TwoMoves m;
  const nlohmann::json j = experiment_json(m.robot, {"gains.yaml", 0.5, 2e-4, 0.05, 7}, m.controller, m.scenarios,
                                           m.results, m.summary);
  for (const auto& r : m.results) ASSERT_FALSE(r.diverged);
  EXPECT_EQ(j.at("gains"), "gains.yaml");
  EXPECT_EQ(j.at("kd_factor"), 0.5);
  EXPECT_EQ(j.at("seed"), 7);
  EXPECT_EQ(j.at("summary").at("responses"), m.summary.responses);
  ASSERT_EQ(j.at("moves").size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& move = j["moves"][k];
    EXPECT_EQ(move.at("joints").size(), static_cast<std::size_t>(m.robot.n_active));
    for (int q = 0; q < m.robot.n_active; ++q)
      EXPECT_EQ(move["joints"].at(m.robot.coordinates[m.robot.n_passive + q].name).at("target"), m.scenarios[k].target[q]);
  }
}

TEST(ExperimentOutput, CsvRowsAreTheKeptStatesAndTheirErrors) {
  const TwoMoves m;
  const ScratchDir dir;
  write_move_csvs(m.robot, dir.path(), m.scenarios, m.results);
  for (std::size_t k = 0; k < 2; ++k) {
    std::istringstream csv(read_all(dir.path() / ("move-0" + std::to_string(k + 1) + ".csv")));
    std::string line;
    std::getline(csv, line);
    const std::string& first = m.robot.coordinates[0].name;
    EXPECT_EQ(line.rfind("t," + first + ",", 0), 0u) << line;
    EXPECT_NE(line.find("," + first + "_error,"), std::string::npos) << line;
    std::size_t rows = 0;
    while (std::getline(csv, line)) {
      const ClosedLoopState& s = m.results[k].trajectory[rows];
      std::istringstream cells(line);
      std::vector<double> v;
      for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
      const int n = m.robot.nq();
      ASSERT_EQ(v.size(), static_cast<std::size_t>(1 + 2 * n + m.robot.n_active)) << line;
      const int a0 = m.robot.n_passive;  // the first active coordinate: error x - x_d
      EXPECT_NEAR(v[1 + n + a0], s.x[a0] - m.scenarios[k].target[0], 1e-7);
      ++rows;
    }
    EXPECT_EQ(rows, m.results[k].trajectory.size());
  }
}

TEST(ExperimentOutput, AMissingCsvFolderIsBadInputNamingIt) {
  const TwoMoves m;
  const ScratchDir dir;
  EXPECT_THROW(write_move_csvs(m.robot, dir.path() / "missing", m.scenarios, m.results), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "missing"));
}

TEST(ExperimentOutput, StepCheckFailsWhenOneMetricMovesTooMuch) {
  nlohmann::json j;
  add_step_check_json(j, {{"RMS error", 1.0, 1.0, 0.0}, {"settling time", 2.0, 1.0, 1.0}});
  ASSERT_EQ(j["step_check"].size(), 2u);
  EXPECT_TRUE(j["step_check"][0]["ok"].get<bool>());
  EXPECT_FALSE(j["step_check"][1]["ok"].get<bool>());
  EXPECT_FALSE(j["step_check_passed"].get<bool>());
}

}  // namespace
}  // namespace fbv::test
