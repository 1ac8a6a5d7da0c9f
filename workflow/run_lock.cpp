#include "workflow/run_lock.hpp"

#include <thread>

#include "common/error.hpp"

namespace rootdem::workflow {

DirectoryLock lock_run_directory(const std::filesystem::path& dir) {
  return DirectoryLock(dir, kRunLockFile, DirectoryLock::Mode::Exclusive, "simulate",
                       "wait for it to finish or choose another --out");
}

bool wait_for_run_directory(const std::filesystem::path& dir, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  for (;;) {
    try {
      const DirectoryLock probe = lock_run_directory(dir);  // released at once
      return true;
    } catch (const EnvironmentError&) {
      if (std::chrono::steady_clock::now() >= until) return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace rootdem::workflow
