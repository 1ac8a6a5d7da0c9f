#include "tests/support/rootdem_command.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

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
  std::vector<std::string> store{ROOTDEM_EXE};
  store.insert(store.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : store) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<std::string> env_store = env;
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  for (char** e = environ; *e; ++e) envp.push_back(*e);
  envp.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  return pid;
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
