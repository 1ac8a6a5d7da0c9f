#pragma once
// Temporary folders and whole-file reads and writes for the tests of every library.
#include <filesystem>
#include <string>

namespace rootdem::test {

// A fresh empty folder under the system temp directory, removed with everything in it at scope end.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A fresh empty folder under the system temp directory, named after `name` and this process, left
// in place (a test removes it when it passes, so a failing one can be looked at).
std::filesystem::path temp_dir(const std::string& name);

// Writes raw bytes to a file (test inputs that must be malformed).
void write_bytes(const std::filesystem::path& path, const std::string& bytes);
// The whole file, byte for byte (empty when it cannot be read).
std::string read_bytes(const std::filesystem::path& path);

}  // namespace rootdem::test
