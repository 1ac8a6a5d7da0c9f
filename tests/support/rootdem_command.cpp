#include "tests/support/rootdem_command.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "common/spawn_logged.hpp"

namespace rootdem::test {

namespace fs = std::filesystem;

namespace {

int exit_code_of(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
}

// Single-quoted for /bin/sh: a quote inside becomes '\''.
std::string shell_quoted(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + '\'';
}

}  // namespace

int start_rootdem(const std::vector<std::string>& args, const fs::path& log, const std::vector<std::string>& env) {
  std::vector<std::string> argv{ROOTDEM_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<std::string> environment = env;  // first, so they win over the test's own
  for (const std::string& kv : current_environment()) environment.push_back(kv);
  return spawn_logged(argv, environment, log);
}

CommandResult run_rootdem(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  const fs::path log = fs::temp_directory_path() / ("rootdem-cmd-" + std::to_string(::getpid()) + ".log");
  const int pid = start_rootdem(args, log, env);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CommandResult r;
  r.exit_code = exit_code_of(status);
  r.output = read_bytes(log);
  fs::remove(log);
  return r;
}

CommandResult run_rootdem_shell(const std::string& arguments) {
  const fs::path log = fs::temp_directory_path() / ("rootdem-cmd-" + std::to_string(::getpid()) + ".log");
  const std::string command = shell_quoted(ROOTDEM_EXE) + " " + arguments + " >" + shell_quoted(log.string()) + " 2>&1";
  CommandResult r;
  r.exit_code = exit_code_of(std::system(command.c_str()));
  r.output = read_bytes(log);
  fs::remove(log);
  return r;
}

SeparateOutputs run_rootdem_separately(const std::vector<std::string>& args) {
  const std::string stem = "rootdem-cmd-" + std::to_string(::getpid());
  const fs::path out = fs::temp_directory_path() / (stem + ".out"), err = fs::temp_directory_path() / (stem + ".err");
  std::string command = shell_quoted(ROOTDEM_EXE);
  for (const std::string& a : args) command += " " + shell_quoted(a);
  command += " >" + shell_quoted(out.string()) + " 2>" + shell_quoted(err.string());
  SeparateOutputs r;
  r.exit_code = exit_code_of(std::system(command.c_str()));
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

fs::path source_path(const std::string& relative) { return fs::path(ROOTDEM_SOURCE_DIR) / relative; }

}  // namespace rootdem::test
