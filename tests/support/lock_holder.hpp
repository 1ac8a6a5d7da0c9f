#pragma once
// A process holding a lock file (flock, as common/dir_lock.hpp takes it), the way a killed sweep's
// dying run still holds its run directory for a moment.
#include <filesystem>
#include <sys/types.h>

namespace rootdem::test {

// Forks a child that takes `lock_file` exclusively, holds it for `hold_ms` and exits; returns its
// pid once it holds the lock (-1 when it could not fork). The caller reaps it (waitpid).
pid_t hold_lock_in_child(const std::filesystem::path& lock_file, int hold_ms);

}  // namespace rootdem::test
