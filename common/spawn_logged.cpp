#include "common/spawn_logged.hpp"

#include <cstring>
#include <fcntl.h>
#include <spawn.h>

#include "common/error.hpp"

extern char** environ;

namespace rootdem {

namespace {

std::vector<char*> c_strings(std::vector<std::string>& store) {
  std::vector<char*> out;
  for (auto& s : store) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

pid_t spawn_logged(const std::vector<std::string>& args, const std::vector<std::string>& env,
                   const std::filesystem::path& log) {
  std::vector<std::string> arg_store = args, env_store = env;
  std::vector<char*> argv = c_strings(arg_store), envp = c_strings(env_store);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw EnvironmentError("cannot start " + args[0] + ": " + std::string(std::strerror(rc)));
  return pid;
}

std::vector<std::string> current_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  return env;
}

}  // namespace rootdem
