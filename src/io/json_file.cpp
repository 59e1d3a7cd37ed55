#include "fbv/io/json_file.hpp"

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
                                                         const std::string& expected) {
  using Json = nlohmann::ordered_json;
  std::vector<std::set<std::string>> open;
  std::string duplicate;
  const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) open.emplace_back();
    if (event == Json::parse_event_t::object_end) open.pop_back();
    if (event == Json::parse_event_t::key && !open.back().insert(parsed.get<std::string>()).second && duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  Json j = Json::parse(text, callback, false);
  if (j.is_discarded()) throw InputError({file.string()}, "malformed JSON: expected " + expected);
  if (!duplicate.empty()) throw InputError({file.string()}, "the key `" + duplicate + "` appears twice in one object");
  return j;
}

}  // namespace fbv
