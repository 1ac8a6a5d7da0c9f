#pragma once
// Running the built rootdem program from tests, as a user does: exit status and everything it printed.
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"  // temp_dir(), read_bytes(): where command tests put and read files

namespace rootdem::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `env` adds NAME=VALUE entries to the test's environment for this one run.
CommandResult run_rootdem(const std::vector<std::string>& args, const std::vector<std::string>& env = {});
// The same with the arguments as one /bin/sh command line (quoting is the caller's).
CommandResult run_rootdem_shell(const std::string& arguments);
// The same with what it printed on stdout and on stderr kept apart.
struct SeparateOutputs {
  int exit_code = -1;
  std::string out, err;
};
SeparateOutputs run_rootdem_separately(const std::vector<std::string>& args);
// Starts rootdem in the background; returns its pid.
int start_rootdem(const std::vector<std::string>& args, const std::filesystem::path& log,
                  const std::vector<std::string>& env = {});
// `args` followed by `extra`: a command line and its variant's options.
inline std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& extra) {
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}
// A file of the source tree, e.g. source_path("tests/scenes/tiny.toml").
std::filesystem::path source_path(const std::string& relative);

}  // namespace rootdem::test
