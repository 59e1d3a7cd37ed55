#include "fbv/io/json_file.hpp"

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"

namespace fbv {

nlohmann::json read_json_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what,
                              const std::string& expected) {
  nlohmann::json j = nlohmann::json::parse(read_input_file(file, max_bytes, what), nullptr, false);
  if (j.is_discarded()) throw InputError({file.string()}, "malformed JSON: expected " + expected);
  return j;
}

}  // namespace fbv
