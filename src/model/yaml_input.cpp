#include "fbv/model/yaml_input.hpp"

#include <cctype>
#include <fstream>
#include <string_view>

#include "fbv/io/input_file.hpp"
#include "fbv/model/expression.hpp"

namespace fbv {
namespace {

bool spells_non_finite(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  if (!text.empty() && text[0] == '.') text.remove_prefix(1);
  std::string word(text);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "nan" || word == "inf" || word == "infinity";
}

}  // namespace

YamlInput::YamlInput(const std::filesystem::path& file) : file_(file) {
  const std::string text = read_input_file(file, kMaxModelFileBytes, "YAML file");
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file.string(), e.mark.line + 1, e.mark.column + 1},
                     "malformed YAML: " + e.msg + ": fix the syntax at this position");
  }
}

SourceLocation YamlInput::location(const YAML::Node& node) const {
  SourceLocation w{file_.string()};
  if (node.IsDefined() && !node.Mark().is_null()) {
    w.line = node.Mark().line + 1;
    w.column = node.Mark().column + 1;
  }
  return w;
}

InputError YamlInput::error(const YAML::Node& node, const std::string& message) const {
  return InputError(location(node), message);
}

YAML::Node YamlInput::require(const YAML::Node& map, const std::string& key) const {
  const YAML::Node n = map[key];
  if (!n) throw error(map, "missing key `" + key + ":`");
  return n;
}

void YamlInput::require_map(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) throw error(node, what + " must be a mapping (key: value)");
}

void YamlInput::require_sequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) throw error(node, what + " must be a list");
}

void YamlInput::allow_keys(const YAML::Node& map, std::initializer_list<const char*> allowed) const {
  for (const auto& kv : map) {
    const std::string key = this->key(kv.first);
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || key == a;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    if (!known) throw error(kv.first, "unknown key `" + key + "`: expected one of " + list);
  }
}

std::string YamlInput::key(const YAML::Node& key) const {
  if (!key.IsScalar()) throw error(key, "a key must be a plain name, not a mapping or a list (YAML's `? ...` form)");
  return key.Scalar();
}

std::string YamlInput::text(const YAML::Node& scalar) const {
  if (!scalar.IsScalar()) throw error(scalar, "expected a single value here");
  return scalar.Scalar();
}

Interval YamlInput::number(const YAML::Node& scalar, const std::string& what) const {
  const std::string t = text(scalar);
  try {
    return Interval::from_decimal(t);
  } catch (const std::invalid_argument&) {
  }
  // YAML and C spell non-finite values as words (nan, .inf, -Infinity); as expressions they would
  // be reported as unknown names, which hides what is wrong.
  if (spells_non_finite(t)) throw error(scalar, what + " '" + t + "' is not a finite number: write a finite decimal");
  // Not a plain decimal: a constant expression ("pi/2", "-0.5*pi", "1/3").
  SourceLocation where = location(scalar);
  where.context = what;
  RoundingScope rounding;
  const Expression e = Expression::parse(t, {}, {}, where);
  const Interval v = e.evaluate<Interval>({});
  if (!v.is_finite()) throw error(scalar, what + " '" + t + "' is not a finite number");
  return v;
}

Interval YamlInput::number_or_range(const YAML::Node& node, const std::string& what) const {
  if (node.IsSequence()) return range(node, what);
  return number(node, what);
}

Interval YamlInput::range(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence() || node.size() != 2) throw error(node, what + " must be `[lo, hi]`");
  const Interval lo = number(node[0], what), hi = number(node[1], what);
  if (lo.lower() > hi.upper()) throw error(node, what + " has lo > hi");
  return Interval(lo.lower(), hi.upper());
}

Vector3<Interval> YamlInput::vector3(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence() || node.size() != 3) throw error(node, what + " must be a list of three numbers");
  return {number(node[0], what), number(node[1], what), number(node[2], what)};
}

std::filesystem::path YamlInput::relative_path(const YAML::Node& scalar) const {
  const std::filesystem::path p = text(scalar);
  return p.is_absolute() ? p : file_.parent_path() / p;
}

}  // namespace fbv
