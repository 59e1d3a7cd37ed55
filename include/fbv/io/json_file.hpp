// A JSON file that fbverify wrote (a result, a region.json), read whole as read_input_file does
// and parsed; malformed JSON is an InputError naming the file and what was expected. Certificates
// have their own stricter parser (duplicate keys refused, src/conditions/certificate.cpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace fbv {

// `what`: the file's role, as for read_input_file; `expected`: what it should be, for the message.
nlohmann::json read_json_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what,
                              const std::string& expected);

// Parses `text` (read from `file`) refusing a key repeated in one object, which nlohmann would
// resolve silently to the last: an InputError naming the file and the key, or what was expected
// when the text is not JSON. For formats read strictly (the shard job and part files).
nlohmann::ordered_json parse_json_without_duplicate_keys(const std::string& text, const std::filesystem::path& file,
                                                         const std::string& expected);

}  // namespace fbv
