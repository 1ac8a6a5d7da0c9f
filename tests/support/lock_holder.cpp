#include "tests/support/lock_holder.hpp"

#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

namespace rootdem::test {

pid_t hold_lock_in_child(const std::filesystem::path& lock_file, int hold_ms) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const std::string file = lock_file.string();
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls from here on
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd < 0 || ::flock(fd, LOCK_EX) != 0) ::_exit(1);
    (void)!::write(ready[1], "x", 1);
    const timespec t{hold_ms / 1000, (hold_ms % 1000) * 1000000L};
    ::nanosleep(&t, nullptr);
    ::_exit(0);
  }
  ::close(ready[1]);
  char c = 0;
  const bool held = pid > 0 && ::read(ready[0], &c, 1) == 1;
  ::close(ready[0]);
  return held ? pid : -1;
}

}  // namespace rootdem::test
