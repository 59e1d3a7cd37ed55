// libFuzzer harness: a certificate file through the reader the checker uses
// (CertificateFile::read). Replaying a parsed certificate re-evaluates its covers, far too dear
// per input; the reader is where untrusted bytes meet the code.
#include "fbv/conditions/certificate.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = fbv::fuzz::scratch_folder();
  const auto file = fbv::fuzz::write_file(dir / "c.json", fbv::fuzz::as_text(data, size));
  fbv::fuzz::refused_or_loaded([&] { fbv::CertificateFile::read(file); });
  return 0;
}
