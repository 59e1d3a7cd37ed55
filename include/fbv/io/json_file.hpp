// A JSON file that fbverify wrote (a result, a region.json), read whole as read_input_file does
// and parsed; malformed JSON is an InputError naming the file and what was expected. Certificates
// have their own stricter parser (duplicate keys refused, src/conditions/certificate.cpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

namespace fbv {

// `what`: the file's role, as for read_input_file; `expected`: what it should be, for the message.
nlohmann::json read_json_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what,
                              const std::string& expected);

// Parses `text` (read from `file`) refusing a key repeated in one object: nlohmann keeps the last
// of two equal keys without a word, so a file with `"verdict"` twice would be read one way here
// and maybe another elsewhere. An InputError naming the file, "not JSON: ..." or "the key `k`
// appears twice in one object", then `advice`. For the formats read strictly (certificates, the
// shard files).
nlohmann::ordered_json parse_json_without_duplicate_keys(const std::string& text, const std::filesystem::path& file,
                                                         const std::string& advice);

// Doubles as the strict formats write them: C99 hex floats ("0x1.8p+1", exact) or "inf", "-inf".
std::string exact_hex(double x);
// nullopt unless `text` is such a number (NaN is not).
std::optional<double> parse_exact_hex(const std::string& text);

}  // namespace fbv
