// The certificate checker: replays a certificate without any search. Kept apart from the
// search code (src/bnb, src/constants) so that what must be trusted stays small.
//
// It re-hashes the inputs, checks that the recorded domain is the model's, that every cover is
// a complete bisection tree of the constant's domain (so its leaves partition it exactly),
// re-evaluates every node of every cover with the constant's inclusion function (the same
// objective the search used: src/constants), checks that the re-derived bound is at least as
// tight as the claimed one and that the witness attains the claimed other side, and re-derives
// every inequality in interval arithmetic from the claimed enclosures and the gains file.
// With `exact`, everything is evaluated with MPFI's proven elementary functions
// (fbv/checker/mpfi_elementary.hpp) instead of glibc's: the replay then does not rest on
// kTranscendentalAssumption. A re-derived bound may then miss the claim by a few ulps; within a
// relative 1e-12 it confirms the claim and the conditions use it (check.cpp, docs/cli.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fbv {

struct CheckOptions {
  bool exact = false;
};

struct CheckReport {
  std::vector<std::string> passed, failed, not_checked;
  std::string elementary_functions;  // the backend's name (fbv::ElementaryBackend)
  bool elementary_functions_proven = false;
  bool ok() const { return failed.empty(); }
};

// Throws InputError if the certificate cannot be read or is not a certificate.
CheckReport check_certificate(const std::filesystem::path& certificate, const CheckOptions& options = {});

}  // namespace fbv
