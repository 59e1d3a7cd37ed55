// `simulate --from-region` as a library call: a region that is not proven is not sampled unless
// a level asks for it; the slice summaries, the worst trajectory and the counterexample list
// agree with the trajectories they summarise; the JSON carries them; a region for another alpha
// is bad input naming its source.
#include "fbv/simulate/from_region.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "fbv/io/input_error.hpp"
#include "fbv/region/region_file.hpp"
#include "simulate/planar_loop.hpp"

namespace fbv::test {
namespace {

struct Planar : PlanarLoop {
  // Not guaranteed: how it was written is in region_check_test.cpp.
  RegionResult region = RegionFile::read(source_dir() / "tests/simulate/data/planar-pitch-1.4-region.json");
};

FromRegionOptions short_run(int samples, double level) {
  FromRegionOptions o{.samples = samples, .seed = 1, .level = level, .check = {}};
  o.check.simulation.duration = 3;
  o.check.convergence.fraction = 0.1;  // 3 s: the slow integral mode has not finished
  return o;
}

TEST(CheckFromRegion, AnUnprovenRegionIsNotSampledWithoutALevel) {
  const Planar p;
  ASSERT_FALSE(p.region.guaranteed);
  const FromRegionCheck c = check_from_region(p.robot, p.controller, p.region, "region.json", short_run(4, 0));
  EXPECT_FALSE(c.checked);
  EXPECT_TRUE(c.trajectories.empty());
  const nlohmann::json j = from_region_json(p.robot, "gains.yaml", p.controller, c, short_run(4, 0));
  EXPECT_EQ(j.at("checked"), false);
  EXPECT_FALSE(j.contains("counterexamples"));
  EXPECT_EQ(j.at("region").at("proven"), false);
}

TEST(CheckFromRegion, SummariesAgreeWithTheTrajectories) {
  const Planar p;
  const FromRegionOptions o = short_run(6, 1e-2);
  const FromRegionCheck c = check_from_region(p.robot, p.controller, p.region, "region.json", o);
  ASSERT_TRUE(c.checked);
  ASSERT_EQ(c.trajectories.size(), 6u);
  int samples = 0;
  for (const SliceSummary& s : c.slices) {
    samples += s.samples;
    double max_increase = -1e300;
    int counterexamples = 0;
    for (const auto& t : c.trajectories)
      if (t.sample.slice == s.slice) {
        max_increase = std::max(max_increase, t.lyapunov.relative_increase);
        counterexamples += t.counterexample();
      }
    EXPECT_EQ(s.max_relative_increase, max_increase) << to_string(s.slice);
    EXPECT_EQ(s.counterexamples, counterexamples) << to_string(s.slice);
  }
  EXPECT_EQ(samples, 6);
  for (const auto& t : c.trajectories)
    EXPECT_LE(t.lyapunov.relative_increase, c.trajectories[c.worst].lyapunov.relative_increase);
  for (std::size_t k = 0; k < c.trajectories.size(); ++k)
    EXPECT_EQ(std::count(c.counterexamples.begin(), c.counterexamples.end(), k), c.trajectories[k].counterexample());
  const nlohmann::json j = from_region_json(p.robot, "gains.yaml", p.controller, c, o);
  EXPECT_EQ(j.at("samples"), 6);
  EXPECT_EQ(j.at("slices").size(), 2u);
  EXPECT_EQ(j.at("worst").at("index"), c.worst);
  EXPECT_EQ(j.at("counterexamples").size(), c.counterexamples.size());
  EXPECT_EQ(j.at("duration"), 3.0);
}

TEST(CheckFromRegion, ARegionForAnotherAlphaIsBadInputNamingIt) {
  Planar p;
  p.controller.alpha *= 1.5;
  try {
    check_from_region(p.robot, p.controller, p.region, "other/region.json", short_run(2, 1e-2));
    FAIL() << "a region for another alpha was sampled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other/region.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fbv::test
