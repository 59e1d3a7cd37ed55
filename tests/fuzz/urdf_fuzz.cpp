// libFuzzer harness: a URDF, read by read_urdf and then loaded as a model whose active joints are
// all its moving joints (the loader's tree walk, fixed-joint merging and inertia sums).
#include "fbv/model/robot_model.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = fbv::fuzz::scratch_folder();
  const auto urdf = fbv::fuzz::write_file(dir / "robot.urdf", fbv::fuzz::as_text(data, size));
  fbv::fuzz::refused_or_loaded([&] {
    if (const auto model = fbv::fuzz::model_for_urdf(fbv::read_urdf(urdf), "robot.urdf"))
      fbv::load_robot_model(fbv::fuzz::write_file(dir / "model.yaml", *model));
  });
  return 0;
}
