// `fbverify eval`: the text form prints each matrix and vector in aligned columns, also for
// --box, whose enclosures "[lo, hi]" are wider than any fixed column.
#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

// The lines of `text` between the line `key:` and the next line ending in ':'.
std::vector<std::string> block(const std::string& text, const std::string& key) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == ':') {
      inside = line == key + ":";
      continue;
    }
    if (inside) lines.push_back(line);
  }
  return lines;
}

TEST(EvalCli, BoxEnclosuresAreInAlignedColumns) {
  const ScratchDir dir;
  const auto r = run_fbverify(dir, "eval " + quoted(write_tiny_model(dir)) + " --box pitch=-0.3:0.2,shoulder=-1.2:0.7");
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  for (const char* key : {"H", "dg_dx", "K_s"}) {
    SCOPED_TRACE(key);
    const auto rows = block(r.out, key);
    ASSERT_GE(rows.size(), 2u) << r.out;
    // Right-aligned columns: every row as long as the first, and each entry's closing bracket
    // at the same place in every row.
    std::vector<std::size_t> ends;
    for (std::size_t at = rows[0].find(']'); at != std::string::npos; at = rows[0].find(']', at + 1)) ends.push_back(at);
    ASSERT_EQ(ends.size(), rows.size()) << rows[0];  // a square matrix of enclosures
    for (const auto& row : rows) {
      EXPECT_EQ(row.size(), rows[0].size()) << row;
      for (const std::size_t at : ends) EXPECT_EQ(row[at], ']') << row;
    }
  }
}

}  // namespace
}  // namespace fbv::test
