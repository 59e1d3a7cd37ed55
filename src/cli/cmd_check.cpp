// fbverify check CERT: replays a certificate (see fbv/checker/check.hpp for what it covers).
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::cli {

void register_check(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("check", "replay a certificate without search");
  static std::string certificate;
  static CheckOptions options;
  cmd->add_option("certificate", certificate, "certificate file (JSON)")->required();
  cmd->add_flag("--exact", options.exact,
                "evaluate sin, cos, tan, exp, log with MPFI (proven) instead of glibc (assumed accurate)");
  cmd->callback([&runner] {
    runner = [] {
      return guarded([] {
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
        return r.ok() ? exit_code::kSuccess : exit_code::kNotCertified;
      });
    };
  });
}

}  // namespace fbv::cli
