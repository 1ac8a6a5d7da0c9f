// The consolidated-bed cache: a bed file found under its key is loaded (or refused and rebuilt),
// then the root grows on it for a few steps. A refused file must be an InputError; a loaded one
// must be safe to step (a numerical failure is caught by the runtime guard as SimulationError).
//
// Input: first byte odd: the rest is the payload of a valid RDBED container (header and checksum
// made here, so the fuzzer reaches the state reader); even: the rest is the whole file.
#include <cstdint>

#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/simulation.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rootdem;
  if (size < 1) return 0;
  static const SceneDef scene = fuzz::micro_scene();
  static const std::filesystem::path cache = [] {
    const auto d = fuzz::scratch_dir() / "beds";
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path bed = bed_path(cache, scene);
  fuzz::write_selected(bed, kBedMagic, kBedVersion, data, size);
  SimulationObserver quiet;
  try {
    Simulation sim(scene);
    sim.prepare_bed(cache, quiet);
    sim.grow(quiet);
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
