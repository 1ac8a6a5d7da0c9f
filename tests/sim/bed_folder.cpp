#include "tests/sim/bed_folder.hpp"

#include "tests/support/small_worlds.hpp"

namespace rootdem::test {

BedFolder::BedFolder(const std::string& name) : path_(temp_dir(name)) {}

BedFolder::~BedFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::unique_ptr<Simulation> BedFolder::prepared(const SceneDef& scene) {
  auto sim = std::make_unique<Simulation>(scene);
  SimulationObserver quiet;
  sim->prepare_bed(path_, quiet);
  return sim;
}

}  // namespace rootdem::test
