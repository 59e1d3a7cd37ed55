// fbverify check CERT...: replays certificates (see fbv/checker/check.hpp for what it covers).
// Several certificates (`fbverify check proofs/*.cert.json`) are one CI gate: every one is
// replayed, and the command fails if any does.
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::cli {

void register_check(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("check", "replay certificates without search");
  static std::vector<std::string> certificates;
  static CheckOptions options;
  cmd->add_option("certificates", certificates, "certificate files (JSON)")->required();
  cmd->add_flag("--exact", options.exact,
                "evaluate sin, cos, tan, exp, log with MPFI (proven) instead of glibc (assumed accurate)");
  cmd->callback([&runner] {
    runner = [] {
      return guarded([] {
        bool all_ok = true;
        for (const auto& certificate : certificates) {
          if (certificates.size() > 1) std::cout << "== " << certificate << "\n";
          const CheckReport r = check_certificate(certificate, options);
          for (const auto& s : r.passed) std::cout << "ok      " << s << "\n";
          for (const auto& s : r.failed) std::cout << "FAILED  " << s << "\n";
          for (const auto& s : r.not_checked) std::cout << "note    " << s << "\n";
          std::cout << "note    elementary functions: " << r.elementary_functions;
          if (r.elementary_functions_proven)
            std::cout << "; the transcendental assumption is not used\n";
          else
            std::cout << "; ASSUMPTION: " << kTranscendentalAssumption << " (--exact replays with MPFI's proven ones)\n";
          std::cout << (r.ok() ? "check: passed\n" : "check: FAILED\n");
          all_ok = all_ok && r.ok();
        }
        return all_ok ? exit_code::kSuccess : exit_code::kNotCertified;
      });
    };
  });
}

}  // namespace fbv::cli
