#pragma once
// Starting a program in the background with its output in a log file: how `rootdem sweep` starts
// its runs and how the tests start rootdem.
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace rootdem {

// Starts argv[0] (a path) with `argv` and exactly `env` (NAME=VALUE) as its environment, stdout and
// stderr both into `log` (truncated). Returns its pid; throws EnvironmentError naming the program
// when it cannot be started.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                   const std::filesystem::path& log);

// This process's environment as NAME=VALUE entries.
std::vector<std::string> current_environment();

}  // namespace rootdem
