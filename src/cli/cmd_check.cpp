// fbverify check CERT...: replays certificates (docs/certificate-format.md lists what it covers).
// Several certificates (`fbverify check proofs/*.cert.json`) are one CI gate: every one is
// replayed, and the command succeeds only if every one replays and certifies.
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
        // Several certificates: the first one that does not replay decides, else the weakest
        // verdict (not certified before inconclusive before certified).
        int worst = exit_code::kSuccess;
        const auto rank = [](int code) {
          return code == exit_code::kCertificateRejected ? 3 : code == exit_code::kNotCertified ? 2 : code == exit_code::kInconclusive ? 1 : 0;
        };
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
          const int code = exit_code_of(r);
          if (!r.replays())
            std::cout << "check: REJECTED: the certificate does not replay (see FAILED above); nothing is proven\n";
          else if (r.verdict == Verdict::kCertified)
            std::cout << "check: passed: the certificate replays and the gains are CERTIFIED\n";
          else
            std::cout << "check: FAILED: the certificate replays, but its verdict is "
                      << (r.verdict == Verdict::kNotCertified ? "NOT CERTIFIED" : "INCONCLUSIVE") << "\n";
          if (rank(code) > rank(worst)) worst = code;
        }
        return worst;
      });
    };
  });
}

}  // namespace fbv::cli
