// fbverify export-mjcf MODEL [--out FILE]: the model as a MuJoCo MJCF document (what
// `fbverify simulate` loads), to stdout or a file.
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/simulate/mjcf_export.hpp"
#include "fbv/io/output_file.hpp"

namespace fbv::cli {
namespace {

struct ExportArgs {
  std::string model, out;
};

int export_mjcf_command(const ExportArgs& a) {
  const std::string xml = export_mjcf(load_model(a.model));
  if (a.out.empty()) {
    std::cout << xml;
    return exit_code::kSuccess;
  }
  write_output_file(a.out, xml, "MJCF file");
  return exit_code::kSuccess;
}

}  // namespace

void register_export_mjcf(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("export-mjcf",
                                 "write the model as MuJoCo MJCF (rigid bodies only: add the suspension and "
                                 "controller as generalized forces)");
  static ExportArgs args;
  cmd->add_option("model", args.model, "model file (YAML)")->required();
  cmd->add_option("--out", args.out, "write to this file instead of stdout");
  cmd->callback([&runner] { runner = [] { return guarded([] { return export_mjcf_command(args); }); }; });
}

}  // namespace fbv::cli
