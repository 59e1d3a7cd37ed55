// libFuzzer harness: a gains file in any of the formats load_gains recognises (fbverify, ROS 1,
// ROS 2), read for the planar model and for the rover (whose joints the ROS seeds name).
#include "fbv/gains/gains.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fbv::RobotModel planar = fbv::load_robot_model(fbv::fuzz::source_dir() / "models/planar/model.yaml");
  static const fbv::RobotModel rover = fbv::load_robot_model(fbv::fuzz::source_dir() / "models/rover/model.yaml");
  static const std::filesystem::path dir = fbv::fuzz::scratch_folder();
  const auto gains = fbv::fuzz::write_file(dir / "gains.yaml", fbv::fuzz::as_text(data, size));
  fbv::fuzz::refused_or_loaded([&] { fbv::model_path_of_gains(gains); });
  for (const fbv::RobotModel* model : {&planar, &rover})
    fbv::fuzz::refused_or_loaded([&] { fbv::load_gains(gains, *model); });
  return 0;
}
