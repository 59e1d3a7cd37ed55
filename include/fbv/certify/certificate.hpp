// Certificates: a versioned JSON file that records everything a verdict rests on — the tool
// version, the SHA-256 of every input file, the domain, the transcendental assumption, each
// constant's enclosure with its cover (the bisection tree and leaf bounds), alpha, and the
// decided inequalities — so that `fbverify check` can replay it without any search.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fbv/certify/conditions.hpp"

namespace fbv {

inline constexpr int kCertificateFormat = 1;

std::string sha256_of_file(const std::filesystem::path& file);

struct CertificateInputs {
  const RobotModel& robot;
  const Gains& gains;
  const ConstantsReport& constants;
  const Interval& alpha;
  bool alpha_chosen;
  const std::vector<ConditionResult>& conditions;
  Verdict verdict;
};

// Paths are written relative to the certificate's folder.
nlohmann::json make_certificate(const CertificateInputs& in, const std::filesystem::path& certificate_file);

}  // namespace fbv
