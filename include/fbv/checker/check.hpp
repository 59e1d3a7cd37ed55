// The certificate checker: replays a certificate without any search, and trusts nothing in it
// but the proof. Kept apart from the search code (src/bnb, src/constants) so that what must be
// trusted stays small. Everything else is recomputed from the model and the gains file and
// compared with what the file claims; any disagreement fails. With `exact`, sin, cos, tan, exp
// and log are MPFI's proven functions (fbv/checker/mpfi_elementary.hpp): the replay then does
// not rest on kTranscendentalAssumption. Every rule checked: docs/certificate-format.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fbv/conditions/conditions.hpp"

namespace fbv {

struct CheckOptions {
  bool exact = false;
};

struct CheckReport {
  std::vector<std::string> passed, failed, not_checked;
  std::string elementary_functions;  // the backend's name (fbv::ElementaryBackend)
  bool elementary_functions_proven = false;
  Verdict verdict = Verdict::kInconclusive;  // re-derived; meaningful only when replays()
  bool replays() const { return failed.empty(); }
};

// Throws InputError (exit 3) if the file is not a readable certificate of this format.
CheckReport check_certificate(const std::filesystem::path& certificate, const CheckOptions& options = {});

// `--constants FILE` of `--certify` and `tune`: the constants a certificate proves, recomputed for
// `robot` as check_certificate recomputes them (every node of each cover re-evaluated with the
// constant's inclusion function, the witness re-evaluated, k_x's validity re-derived), so that
// nothing the file claims is trusted: a cover only says how finely to cut the domain. Reused only
// when the certificate is of this model (the model file and every file it reads hash the same),
// only constants whose replay agrees with the file bit for bit, and the minima over
// ||x_p|| <= k_x only with k_x (replayed over the ball of the reused k_x). A `constants --json`
// file has no covers, so nothing in it is reused. Throws InputError for any other file.
struct ReusedConstants {
  std::vector<CertifiedConstant> constants;  // k_x before the minima over its ball
  std::vector<std::string> notes;            // one line each: what was reused and what not, and why
};
ReusedConstants reuse_certified_constants(const std::filesystem::path& file, const RobotModel& robot);

// What a CI gate acts on: 0 only if the certificate replays and its re-derived verdict is
// certified; 1 not certified, 2 inconclusive; exit_code::kCertificateRejected if it does not
// replay.
int exit_code_of(const CheckReport& report);

}  // namespace fbv
