// `fbverify info`: what fbverify understood of a model file, here the base and the mount that a
// model file declares instead of a wrapper URDF (docs/model-format.md, "Mounting an arm").
#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

TEST(InfoCli, ShowsTheMergedBaseAndTheMount) {
  const ScratchDir dir;
  const std::string base_and_mount =
      "base: {mass: 60.5, com: [0.03, -0.02, 0.1], inertia: {ixx: 2.1, iyy: 3.4, izz: 4.0, ixy: 0.1}}\n"
      "mount: {xyz: [0.25, -0.04, 0.2], rpy: [0, 0, 1.2]}\n";
  const auto r = run_fbverify(dir, "info " + quoted(write_tiny_model(dir, std::string(kTinyModel) + base_and_mount)));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  EXPECT_EQ(r.err, "");
  // Read back from the merged body: the COM and the inertia about it are those declared.
  EXPECT_NE(r.out.find("(base)           60.5 (model file `base:`"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("COM [0.03, -0.02, 0.1] m, inertia about the COM ixx 2.1 iyy 3.4 izz 4 ixy 0.1 ixz 0 iyz 0"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total            64"), std::string::npos) << r.out;  // 3.5 kg of arm and 60.5 of base
  EXPECT_NE(r.out.find("mount: the URDF root link at xyz [0.25, -0.04, 0.2] m, rpy [0, 0, 1.2] rad"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace fbv::test
