// The certificate file: a versioned JSON document that `fbverify check` replays without search.
// CertificateFile is its one owner (as Ibex's CovFile is of covers): it writes, reads and
// versions the format; the schema is docs/certificate-format.md.
//
// What a certificate carries is the proof, plus claims the checker recomputes: the inputs'
// hashes (which files, exactly), each constant's cover (split tree and leaf bounds) and witness
// (the proof), and each constant's sense, domain, enclosure and validity, alpha, the conditions
// and the verdict (claims: recomputed from the model and gains and compared, never trusted).
// Reading is strict: an unknown or missing field, a duplicate key, a wrong type, a number that
// is not an exact hexadecimal double (or is NaN), lower > upper: an InputError naming the file
// and the field.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fbv/conditions/conditions.hpp"

namespace fbv {

inline constexpr const char* kCertificateFormatName = "fbverify-certificate";  // its "format" field
// 3: the leaf bounds of H and dg/dx also intersect their affine form's eigenvalue bounds, so a
// format-2 cover no longer replays bit for bit; it is refused as another format instead.
inline constexpr int kCertificateFormatVersion = 3;

// What every certificate says it covers, and the checker requires verbatim.
extern const char* const kCertificateScope;

struct CertificateConstant {
  ConstantId id = ConstantId::kLambdaMaxH;
  Sense sense = Sense::kSupremum;  // as claimed: the checker compares it with the constant's
  double lower = 0, upper = 0;  // the claimed enclosure
  bool valid = true;
  std::vector<std::pair<std::string, double>> witness;  // the problem's coordinates, then payload.*
  std::vector<std::string> cover_coordinates;
  bnb::Cover cover;
};

struct CertificateCondition {
  ConditionId id = ConditionId::k45;
  Truth truth = Truth::kUndecided;
  bool decides = true;
  Interval value, threshold, margin;
};

struct Certificate {
  std::string tool_version;
  std::string transcendental_assumption;
  std::string scope;
  // Paths as written: relative to the certificate's folder (generic form).
  std::string model, gains;
  std::vector<std::pair<std::string, std::string>> input_sha256;  // path -> lowercase hex
  std::vector<std::pair<std::string, Interval>> domain;          // coordinate -> range, in model order
  Interval alpha;
  bool alpha_chosen = false;
  // --assume-integral: the PID of the `i:` values, where the file's controller clamps the
  // integral term to 0 (GainsOptions). The checker loads the gains the same way and says so.
  bool assume_integral = false;
  std::vector<CertificateConstant> constants;
  std::vector<CertificateCondition> conditions;
  Verdict verdict = Verdict::kInconclusive;
};

class CertificateFile {
 public:
  // Throws InputError (the file, the field) for anything that is not a certificate of
  // kCertificateFormatVersion, and for unreadable, special or oversized files.
  static Certificate read(const std::filesystem::path& file);
  static std::string to_text(const Certificate& c);
  // Throws InputError if the file cannot be written (no partial file is left).
  static void write(const Certificate& c, const std::filesystem::path& file);
};

// SHA-256 of a regular file's bytes, lowercase hex. Throws InputError (read_input_file's).
std::string sha256_of_file(const std::filesystem::path& file);

// The certificate of a certification run, its paths relative to `certificate_file`'s folder.
struct CertificateInputs {
  const RobotModel& robot;
  const Gains& gains;
  const ConstantsReport& constants;  // its constants_the_conditions_use() are recorded
  const Interval& alpha;
  bool alpha_chosen;
  const std::vector<ConditionResult>& conditions;
  Verdict verdict;
};
Certificate make_certificate(const CertificateInputs& in, const std::filesystem::path& certificate_file);

// The files a certificate for this model and gains must hash: every file the model loader and
// the gains loader read (model file, URDF, suspension file, gains file), each as written in the
// certificate (relative to its folder) and as read.
std::vector<std::pair<std::string, std::filesystem::path>> certified_inputs(const RobotModel& robot, const Gains& gains,
                                                                            const std::filesystem::path& certificate_folder);

}  // namespace fbv
