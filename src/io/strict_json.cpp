#include "fbv/io/strict_json.hpp"

#include "fbv/io/input_error.hpp"
#include "fbv/io/json_file.hpp"

namespace fbv {

StrictJsonReader::StrictJsonReader(std::filesystem::path file, std::string advice, std::string unknown_field_note)
    : file_(std::move(file)), advice_(std::move(advice)), unknown_field_note_(std::move(unknown_field_note)) {}

void StrictJsonReader::fail(const std::string& path, const std::string& message) const {
  throw InputError({file_.string(), 0, 0, path.empty() ? "" : "field `" + path + "`"}, message + advice_);
}

void StrictJsonReader::keys(const JsonField& f, std::initializer_list<const char*> expected) const {
  if (!f.j.is_object()) fail(f.path, "expected an object");
  for (const char* k : expected)
    if (!f.j.contains(k)) fail(f.path, std::string("missing field `") + k + "`");
  for (const auto& [k, v] : f.j.items()) {
    bool known = false;
    for (const char* e : expected) known = known || k == e;
    if (!known) fail(f.path, "unknown field `" + k + "`" + unknown_field_note_);
  }
}

JsonField StrictJsonReader::at(const JsonField& f, const char* key) const {
  return {f.j.at(key), f.path.empty() ? key : f.path + "." + key};
}
JsonField StrictJsonReader::at(const JsonField& f, std::size_t i) const {
  return {f.j.at(i), f.path + "[" + std::to_string(i) + "]"};
}

std::string StrictJsonReader::text(const JsonField& f) const {
  if (!f.j.is_string()) fail(f.path, "expected a string");
  return f.j.get<std::string>();
}
bool StrictJsonReader::boolean(const JsonField& f) const {
  if (!f.j.is_boolean()) fail(f.path, "expected true or false");
  return f.j.get<bool>();
}
const nlohmann::ordered_json& StrictJsonReader::array(const JsonField& f) const {
  if (!f.j.is_array()) fail(f.path, "expected an array");
  return f.j;
}
std::size_t StrictJsonReader::count(const JsonField& f) const {
  if (!f.j.is_number_unsigned()) fail(f.path, "expected a whole number >= 0");
  return f.j.get<std::size_t>();
}
double StrictJsonReader::number(const JsonField& f) const {
  const std::string s = text(f);
  if (const auto x = parse_exact_hex(s)) return *x;
  fail(f.path, "`" + s + "` is not a hexadecimal double such as 0x1.8p+1");
}
std::vector<double> StrictJsonReader::numbers(const JsonField& f) const {
  std::vector<double> xs;
  for (std::size_t i = 0; i < array(f).size(); ++i) xs.push_back(number(at(f, i)));
  return xs;
}
Interval StrictJsonReader::interval(const JsonField& f) const {
  if (!f.j.is_array() || f.j.size() != 2) fail(f.path, "expected [lower, upper]");
  const double lo = number(at(f, std::size_t{0})), hi = number(at(f, std::size_t{1}));
  if (!(lo <= hi)) fail(f.path, "lower end above the upper end");
  return Interval(lo, hi);
}

std::vector<std::pair<std::string, double>> StrictJsonReader::named_values(const JsonField& f) const {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < array(f).size(); ++i) {
    const JsonField e = at(f, i);
    keys(e, {"name", "value"});
    out.emplace_back(text(at(e, "name")), number(at(e, "value")));
  }
  return out;
}

}  // namespace fbv
