// Checks that the kept corpus still reaches the readers it is for: of the bed and checkpoint
// inputs, at least one must load as a bed from the cache, and one as a checkpoint, in today's
// formats. A format bump leaves every kept input refused at its first field, and the replays stay
// green while they exercise nothing but that refusal (so it was from world-state format 4 to 6,
// 2026-12-18); this test fails then, until the corpus is regrown from `fuzz_make_seeds`' seeds.
// Usage: fuzz_corpus_fresh BED_CORPUS_DIR CHECKPOINT_CORPUS_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/simulation.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace fs = std::filesystem;
using namespace rootdem;

namespace {

std::vector<std::uint8_t> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int loaded_beds(const fs::path& dir) {
  const SceneDef scene = fuzz::micro_scene();
  const fs::path cache = fuzz::scratch_dir() / "fresh-beds";
  fs::create_directories(cache);
  int loaded = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto in = bytes_of(e.path());
    if (in.empty()) continue;
    fuzz::write_selected(bed_path(cache, scene), kBedMagic, kBedVersion, in.data(), in.size());
    SimulationObserver quiet;
    try {
      Simulation sim(scene);
      sim.prepare_bed(cache, quiet);
      loaded += sim.bed().from_cache ? 1 : 0;
    } catch (const InputError&) {
    }
  }
  return loaded;
}

int loaded_checkpoints(const fs::path& dir) {
  const SceneDef scene = fuzz::micro_scene();
  const fs::path path = fuzz::scratch_dir() / "fresh.rdck";
  int loaded = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto in = bytes_of(e.path());
    if (in.empty()) continue;
    fuzz::write_selected(path, kCheckpointMagic, kCheckpointVersion, in.data(), in.size());
    try {
      Simulation sim(scene);
      sim.load_checkpoint(path);
      ++loaded;
    } catch (const InputError&) {
    }
  }
  return loaded;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_corpus_fresh BED_CORPUS_DIR CHECKPOINT_CORPUS_DIR\n");
    return 2;
  }
  const int beds = loaded_beds(argv[1]);
  const int checkpoints = loaded_checkpoints(argv[2]);
  std::printf("corpus inputs that load: %d beds, %d checkpoints\n", beds, checkpoints);
  if (beds > 0 && checkpoints > 0) return 0;
  std::fprintf(stderr, "fuzz_corpus_fresh: no kept %s input loads in today's format: regrow the corpus (tests/fuzz/README.md)\n",
               beds == 0 ? "bed" : "checkpoint");
  return 1;
}
