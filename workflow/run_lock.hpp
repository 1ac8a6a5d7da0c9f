#pragma once
// One writer per run directory: `rootdem simulate` holds DIR/.rootdem-run.lock (common/dir_lock.hpp)
// while it runs, and a second one on the directory is refused (exit status 3).
#include <chrono>
#include <filesystem>

#include "common/dir_lock.hpp"

namespace rootdem::workflow {

inline constexpr const char* kRunLockFile = ".rootdem-run.lock";

// Takes the run lock, or throws EnvironmentError naming the holder's pid.
DirectoryLock lock_run_directory(const std::filesystem::path& dir);

// Waits, polling, until no process holds the run lock of `dir`, at most `limit`. A killed sweep's
// run is killed with it but may take a moment to die (and so to release its lock): the next sweep
// waits for it instead of failing that run. True when the lock is free.
bool wait_for_run_directory(const std::filesystem::path& dir, std::chrono::milliseconds limit);

}  // namespace rootdem::workflow
