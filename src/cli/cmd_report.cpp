// fbverify report RESULT.json --out FILE...: renders a saved certification result (the JSON of
// `--certify --json-out`) as Markdown, HTML or JUnit XML, by each file's extension.
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/report/report.hpp"

namespace fbv::cli {

void register_report(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("report", "render a saved certification result as .md, .html or JUnit .xml");
  static std::string result;
  static std::vector<std::string> outputs;
  cmd->add_option("result", result, "result JSON (from `fbverify --certify GAINS --json-out FILE`)")->required();
  cmd->add_option("--out", outputs, "report file: .md, .html or .xml (JUnit); repeat for several")->required();
  cmd->callback([&runner] {
    runner = [] {
      return guarded([] {
        for (const auto& file : outputs) report::format_of(file);  // every name checked before any file is written
        const report::Result r = report::ResultFile::read(result);
        for (const auto& file : outputs) {
          report::write_report(file, r);
          std::cout << "wrote " << file << "\n";
        }
        return exit_code::kSuccess;
      });
    };
  });
}

}  // namespace fbv::cli
