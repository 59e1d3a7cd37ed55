// libFuzzer harness: a model file (YAML and its suspension expressions), loaded by
// load_robot_model beside the URDFs and the suspension file the shipped models name.
#include "fbv/model/robot_model.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = fbv::fuzz::model_folder();
  const auto model = fbv::fuzz::write_file(dir / "model.yaml", fbv::fuzz::as_text(data, size));
  fbv::fuzz::refused_or_loaded([&] { fbv::load_robot_model(model); });
  return 0;
}
