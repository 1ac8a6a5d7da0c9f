// Snapshots (RUN/snapshots/*.snap): load_snapshot, then every disk and chain index is read as the
// renderer would. A refused file must be an InputError.
//
// Input: first byte odd: the rest is the payload of a valid RDSNAP container; even: the whole file.
#include <cmath>
#include <cstdint>

#include "common/error.hpp"
#include "sim/snapshot_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rootdem;
  if (size < 1) return 0;
  const std::filesystem::path path = fuzz::scratch_dir() / "state.snap";
  fuzz::write_selected(path, "RDSNAP", 1, data, size);  // payloads in the version-1 layout
  try {
    const Snapshot s = load_snapshot(path);
    double sum = 0;
    for (const auto& d : s.disks) sum += d.x_mm + d.y_mm + d.radius_mm;
    for (auto i : s.root_chain) sum += s.disks.at(i).radius_mm;
    if (!std::isfinite(sum) && s.disks.size() < 4) return 0;  // the value is only used
  } catch (const InputError&) {
  }
  return 0;
}
