#include "fbv/io/json_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"

namespace fbv {

nlohmann::json read_json_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what,
                              const std::string& expected) {
  nlohmann::json j = nlohmann::json::parse(read_input_file(file, max_bytes, what), nullptr, false);
  if (j.is_discarded()) throw InputError({file.string()}, "malformed JSON: expected " + expected);
  return j;
}

nlohmann::ordered_json parse_json_without_duplicate_keys(const std::string& text, const std::filesystem::path& file,
                                                         const std::string& advice) {
  using Json = nlohmann::ordered_json;
  // The parser's callback sees every key: each open object's keys are tracked.
  std::vector<std::set<std::string>> open;
  std::string duplicate;
  const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: open.emplace_back(); break;
      case Json::parse_event_t::object_end: open.pop_back(); break;
      case Json::parse_event_t::key:
        if (!open.back().insert(parsed.get<std::string>()).second && duplicate.empty()) duplicate = parsed.get<std::string>();
        break;
      default: break;
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, callback);
  } catch (const Json::exception& e) {
    throw InputError({file.string()}, std::string("not JSON: ") + e.what() + advice);
  }
  if (!duplicate.empty()) throw InputError({file.string()}, "the key `" + duplicate + "` appears twice in one object" + advice);
  return j;
}

std::string exact_hex(double x) {
  char t[40];
  std::snprintf(t, sizeof t, "%a", x);
  return t;
}

std::optional<double> parse_exact_hex(const std::string& s) {
  const std::size_t sign = !s.empty() && s[0] == '-';
  if (s == "inf" || s == "-inf") return sign ? -INFINITY : INFINITY;
  if (s.compare(sign, 2, "0x") != 0) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || std::isnan(x)) return std::nullopt;
  return x;
}

}  // namespace fbv
