// read_json_file: what fbverify wrote comes back parsed; anything else is one InputError that
// names the file and says what was expected, never a parser exception.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fbv
