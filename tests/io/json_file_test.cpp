// read_json_file: what fbverify wrote comes back parsed; anything else is one InputError that
// names the file and says what was expected, never a parser exception.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/io/json_file.hpp"

namespace fbv {
namespace {

std::filesystem::path file_with(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("fbv-json-file-test-" + name);
  std::ofstream(path) << text;
  return path;
}

std::string error_reading(const std::filesystem::path& file) {
  try {
    read_json_file(file, kMaxModelFileBytes, "result file", "the output of `fbverify --certify --json`");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, ReadsWhatWasWritten) {
  const auto file = file_with("ok.json", R"({"verdict": "certified", "alpha": 0.5})");
  const nlohmann::json j = read_json_file(file, kMaxModelFileBytes, "result file", "a result");
  EXPECT_EQ(j["verdict"], "certified");
  EXPECT_EQ(j["alpha"], 0.5);
}

TEST(JsonFile, MalformedJsonNamesTheFileAndWhatWasExpected) {
  for (const char* text : {"", "{\"verdict\": ", "[1, 2,]", "verdict: certified"}) {
    SCOPED_TRACE(text);
    const auto file = file_with("bad.json", text);
    EXPECT_EQ(error_reading(file), file.string() + ": malformed JSON: expected the output of `fbverify --certify --json`");
  }
}

TEST(JsonFile, AMissingFileIsAnInputErrorToo) {
  const std::string message = error_reading("/no/such/dir/result.json");
  EXPECT_NE(message.find("/no/such/dir/result.json"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot read this result file"), std::string::npos) << message;
}

TEST(StrictJson, ARepeatedKeyIsRefusedAtAnyDepth) {
  EXPECT_NO_THROW(parse_json_without_duplicate_keys(R"({"a": {"b": 1}, "b": [{"b": 2}]})", "f.json", ""));
  try {
    parse_json_without_duplicate_keys(R"({"a": [{"b": 1, "b": 2}]})", "f.json", " (see the docs)");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: the key `b` appears twice in one object (see the docs)");
  }
  EXPECT_THROW(parse_json_without_duplicate_keys("{", "f.json", ""), InputError);
}

TEST(StrictJson, HexDoublesRoundTripExactlyAndNothingElseIsOne) {
  for (const double x : {0.1, -1.0 / 3, 5e-324, 1.7976931348623157e308, 0.0, -0.0, double(INFINITY), -double(INFINITY)}) {
    const auto back = parse_exact_hex(exact_hex(x));
    ASSERT_TRUE(back) << exact_hex(x);
    EXPECT_EQ(*back, x);
    EXPECT_EQ(std::signbit(*back), std::signbit(x));
  }
  for (const char* text : {"0.1", "1e3", "nan", "0x1p+0 ", "", "-", "0x", "inf0"}) EXPECT_FALSE(parse_exact_hex(text)) << text;
}

}  // namespace
}  // namespace fbv
