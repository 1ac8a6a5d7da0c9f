// Checkpoints: load_checkpoint on a Simulation of the scene, then growth to the end. A refused
// file must be an InputError; a loaded one must be safe to step (a numerical failure is caught
// by the runtime guard as SimulationError).
//
// Input: first byte odd: the rest is the payload of a valid RDCKPT container; even: the whole file.
#include <cstdint>

#include "common/error.hpp"
#include "sim/simulation.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rootdem;
  if (size < 1) return 0;
  static const SceneDef scene = fuzz::micro_scene();
  const std::filesystem::path path = fuzz::scratch_dir() / "checkpoint.rdck";
  fuzz::write_selected(path, kCheckpointMagic, kCheckpointVersion, data, size);
  SimulationObserver quiet;
  try {
    Simulation sim(scene);
    sim.load_checkpoint(path);
    sim.grow(quiet);
    (void)sim.snapshot();
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
