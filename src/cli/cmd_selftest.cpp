// fbverify selftest: verifies the floating-point environment interval bounds depend on.
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/core/selftest.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::cli {

void register_selftest(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("selftest", "check the floating-point environment (rounding, FTZ/DAZ)");
  cmd->callback([&runner] {
    runner = [] {
      bool all = true;
      for (const auto& c : run_selftest()) {
        std::cout << (c.passed ? "ok    " : "FAIL  ") << c.name << "  (" << c.detail << ")\n";
        all = all && c.passed;
      }
      std::cout << (all ? "selftest: all checks passed\n" : "selftest: FAILED\n");
      return all ? exit_code::kSuccess : exit_code::kInternal;
    };
  });
}

}  // namespace fbv::cli
