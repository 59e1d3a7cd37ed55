// CLI benchmark: how the time to certify the constants grows with the arm's dimension. The
// rover base (3 passive coordinates, the real suspension) carries 2...6 active joints: the real
// arm's Joint_1..Joint_4 (the rest locked) and, beyond 4, synthetic links appended to Link_4.
// Prints a Markdown table (scripts/scaling-benchmark.sh writes benchmarks/results/scaling.md).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fbv/conditions/conditions.hpp"
#include "fbv/constants/constants.hpp"

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A light link on a revolute joint about y then x, alternating, 0.1 m beyond its parent.
std::string synthetic_link(int index) {
  const std::string parent = fmt::format("Link_{}", index - 1);
  return fmt::format(R"(
  <link name="Link_{0}">
    <inertial><origin xyz="0.05 0 0" rpy="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/></inertial>
  </link>
  <joint name="Joint_{0}" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/><parent link="{1}"/><child link="Link_{0}"/>
    <axis xyz="{2}"/><limit lower="-1.57" upper="1.57" effort="10" velocity="1"/>
  </joint>
)",
                     index, parent, index % 2 ? "0 1 0" : "1 0 0");
}

// The rover of model-small-passive.yaml with `active` arm joints, written to `dir`.
std::filesystem::path write_model(const std::filesystem::path& rover, const std::filesystem::path& dir, int active) {
  std::filesystem::create_directories(dir);
  std::string urdf = read_text(rover / "robot_controlsim_v3.urdf");
  std::string extra;
  for (int i = 5; i <= active; ++i) extra += synthetic_link(i);
  urdf.insert(urdf.rfind("</robot>"), extra);
  std::ofstream(dir / "arm.urdf") << urdf;
  std::string joints, locked;
  for (int i = 1; i <= active; ++i) joints += fmt::format("{}Joint_{}", i > 1 ? ", " : "", i);
  for (int i = active + 1; i <= 4; ++i) locked += fmt::format("{}Joint_{}: 0", locked.empty() ? "" : ", ", i);
  std::ofstream(dir / "model.yaml") << fmt::format(R"(urdf: arm.urdf
passive:
  - {{name: z,     type: prismatic, axis: [0, 0, 1], range: [-0.05, 0.05]}}
  - {{name: pitch, type: revolute,  axis: [0, 1, 0], range: [-0.1, 0.1]}}
  - {{name: roll,  type: revolute,  axis: [1, 0, 0], range: [-0.1, 0.1]}}
active: [{}]
{}gravity: [0, 0, -9.81]
preload: {{cancel_weight: [z]}}
suspension:
  file: {}
  coordinates: {{z: z, qRoll: roll, qPitch: pitch}}
)",
                                                   joints, locked.empty() ? "" : "locked: {" + locked + "}\n",
                                                   std::filesystem::absolute(rover / "suspension_8legs.yaml").string());
  return dir / "model.yaml";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_scaling ROVER_MODEL_DIR [relative-gap] [time-limit-per-constant]\n");
    return 3;
  }
  const std::filesystem::path rover = argv[1];
  fbv::ConstantsOptions o;
  o.relative_gap = argc > 2 ? std::atof(argv[2]) : 1e-3;
  o.time_limit_seconds = argc > 3 ? std::atof(argv[3]) : 30;
  const auto& ids = fbv::constants_the_conditions_use();
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("fbv-scaling-{}", ::getpid());
  std::printf("Constants of the conditions (45)-(50) to a relative gap of %.0e (budget %.0f s per constant), all threads.\n\n",
              o.relative_gap, o.time_limit_seconds);
  std::string header = "| active joints | dimension |";
  std::string rule = "|---|---|";
  for (const fbv::ConstantId id : ids) {
    header += fmt::format(" {} s (gap) |", fbv::to_string(id));
    rule += "---|";
  }
  std::printf("%s total s |\n%s---|\n", header.c_str(), rule.c_str());
  for (int active = 2; active <= 6; ++active) {
    const fbv::RobotModel robot = fbv::load_robot_model(write_model(rover, dir / std::to_string(active), active));
    const auto start = std::chrono::steady_clock::now();
    const fbv::ConstantsReport r = fbv::compute_constants(robot, o, ids);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string row = fmt::format("| {} | {} |", active, robot.nq());
    for (const fbv::ConstantId id : ids) {
      const auto& c = r.get(id);
      row += fmt::format(" {:.2f} ({:.0e}{}) |", c.seconds, c.relative_gap(),
                         c.status == fbv::bnb::Status::kGapReached ? "" : ", budget");
    }
    std::printf("%s %.1f |\n", row.c_str(), wall);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
