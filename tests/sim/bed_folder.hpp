#pragma once
// A fresh temporary folder serving as the bed cache of one test's simulations; removed with it, so
// a failed test leaves nothing behind either.
#include <filesystem>
#include <memory>
#include <string>

#include "sim/simulation.hpp"

namespace rootdem::test {

class BedFolder {
 public:
  explicit BedFolder(const std::string& name);
  BedFolder(const BedFolder&) = delete;
  BedFolder& operator=(const BedFolder&) = delete;
  ~BedFolder();

  const std::filesystem::path& path() const { return path_; }

  // A simulation of `scene` with its bed prepared through this cache (loaded when already there).
  std::unique_ptr<Simulation> prepared(const SceneDef& scene);

 private:
  std::filesystem::path path_;
};

}  // namespace rootdem::test
