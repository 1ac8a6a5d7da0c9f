// What fuzzing the simulator's readers found (tests/fuzz/README.md), each pinned down by name:
// the input files themselves are replayed by the fuzz_replay_* tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "common/binary_io.hpp"
#include "common/error.hpp"
#include "sim/bed_cache.hpp"
#include "sim/cell_grid.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshot.hpp"
#include "sim/soil_generation.hpp"
#include "sim/world_state_io.hpp"
#include "tests/sim/bed_folder.hpp"
#include "tests/sim/sim_scenes.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

namespace fs = std::filesystem;

// The tiny scene cut to a dozen elements and a few dozen steps.
SceneDef small_scene() {
  return test::tiny_scene({"box.width_mm=10.0", "box.height_mm=30.0", "box.generation_height_mm=30.0", "soil.count=8",
                           "consolidation.duration_s=0.0005", "root.n0_x_mm=5.0", "root.n0_y_mm=12.0",
                           "root.initial_elements=4", "root.zone_elements=[1, 1]", "growth.duration_s=0.0005",
                           "output.times_s=[0.0, 0.0005]", "output.timeseries_every_s=0.0001",
                           "output.checkpoint_every_s=0.0002", "numerics.threads=1"});
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Overwrites the u32 at `payload_offset` of a rootdem container and makes its checksum valid again,
// so only the reader's own checks can refuse it.
void patch_u32(const fs::path& file, std::size_t payload_offset, std::uint32_t value) {
  std::vector<char> b = bytes_of(file);
  constexpr std::size_t header = 20;
  std::memcpy(b.data() + header + payload_offset, &value, sizeof value);
  const std::size_t size = b.size() - header - 8;
  const std::uint64_t sum = fnv1a64(b.data() + header, size);
  std::memcpy(b.data() + header + size, &sum, sizeof sum);
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(b.data(), static_cast<std::streamsize>(b.size()));
}

// The same for a double.
void patch_f64(const fs::path& file, std::size_t payload_offset, double value) {
  std::uint32_t halves[2];
  std::memcpy(halves, &value, sizeof value);
  patch_u32(file, payload_offset, halves[0]);
  patch_u32(file, payload_offset + 4, halves[1]);
}

class CheckpointOnce : public SimulationObserver {
 public:
  CheckpointOnce(Simulation& sim, fs::path path) : sim_(sim), path_(std::move(path)) {}
  void on_checkpoint() override {
    if (!fs::exists(path_)) sim_.save_checkpoint(path_);
  }

 private:
  Simulation& sim_;
  fs::path path_;
};

// A checkpoint of the small scene written during growth (loaded once as a check that it is whole),
// with the offset of its root state in the payload: after the bed key, the phase and the world
// state as the checkpoint holds it (the root has grown since the bed).
struct SmallCheckpoint {
  fs::path path;
  std::size_t root_state_offset = 0;
  std::size_t chain_length = 0;
};

SmallCheckpoint small_checkpoint(const fs::path& dir) {
  const SceneDef scene = small_scene();
  Simulation sim(scene);
  CheckpointOnce saver(sim, dir / "ck.rdck");
  sim.prepare_bed({}, saver);
  sim.grow(saver);
  Simulation fine(scene);
  fine.load_checkpoint(dir / "ck.rdck");
  BinaryWriter head;
  head.put_string(bed_key(scene));
  head.put<std::uint8_t>(1);
  write_world_state(fine.world(), head);
  return {dir / "ck.rdck", head.bytes().size(), fine.root().chain().size()};
}

// Finding (checkpoint harness): an element position of -6.7e100 m in a checkpoint overflowed the
// int cell index (undefined behaviour). Coordinates are clamped before the conversion.
TEST(FuzzFindings, CellIndexOfAFarAwayOrNonFiniteCoordinateIsABorderCell) {
  CellGrid g;
  g.configure(0.01, 0.03, 0.0025);
  const int last = g.nx() * g.ny() - 1;
  EXPECT_EQ(g.cell_of(-6.662e100, 0.0), 0);
  EXPECT_EQ(g.cell_of(1e300, 1e300), last);
  EXPECT_EQ(g.cell_of(0.0, 1e300), last - (g.nx() - 1));
  EXPECT_EQ(g.cell_of(std::nan(""), 0.0), 0);
  EXPECT_EQ(g.cell_of(std::numeric_limits<double>::infinity(), 0.0), 0);
  const int inside = g.cell_of(0.005, 0.0);
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, g.nx() - 1);
}

// Finding (checkpoint and bed harnesses): a root chain naming an element that is not a root
// element (or none at all) sent the force code out of bounds. The reader now refuses it.
TEST(FuzzFindings, CheckpointWhoseRootChainNamesASoilElementIsRefused) {
  const fs::path dir = test::temp_dir("fuzz-checkpoint");
  const SmallCheckpoint ck = small_checkpoint(dir);
  const SceneDef scene = small_scene();
  // The root chain: u64 length, then u32 indices.
  patch_u32(ck.path, ck.root_state_offset + 8, 0);  // element 0 is soil
  Simulation bad(scene);
  try {
    bad.load_checkpoint(ck.path);
    FAIL() << "a root chain through a soil element was loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("root chain index out of range"), std::string::npos) << e.what();
  }
  patch_u32(ck.path, ck.root_state_offset + 8, 1u << 30);  // no such element
  EXPECT_THROW(Simulation(scene).load_checkpoint(ck.path), InputError);
  fs::remove_all(dir);
}

TEST(FuzzFindings, CachedBedWhoseRootChainIsCorruptIsRebuiltNotLoaded) {
  test::BedFolder beds("fuzz-bed");
  const SceneDef scene = small_scene();
  BinaryWriter world;
  write_world_state(beds.prepared(scene)->world(), world);
  patch_u32(bed_path(beds.path(), scene), world.bytes().size() + 8, 0);
  const auto second = beds.prepared(scene);
  EXPECT_FALSE(second->bed().from_cache);
  SimulationObserver quiet;
  EXPECT_NO_THROW(second->grow(quiet));
}

// Finding (bed and checkpoint harnesses, once their payloads reached the readers again): a root
// element of radius 1e177 m overflowed the int cell span of the root-soil search in snapshot_build
// (UBSan: float-cast-overflow). The world-state reader now refuses a radius beyond the scene's box.
TEST(FuzzFindings, WorldStateWithARadiusWiderThanTheBoxOrANaNIsRefused) {
  const fs::path dir = test::temp_dir("fuzz-radius");
  const SceneDef scene = small_scene();
  World w(scene);
  place_soil(w, scene, {});
  w.step();
  auto save_with_radius = [&](double r) {
    const double kept = w.particles().props.radius_m.back();
    w.particles().props.radius_m.back() = r;
    BinaryWriter out;
    write_world_state(w, out);
    w.particles().props.radius_m.back() = kept;
    out.save(dir / "state.bin", "RDTEST", 1);
  };
  auto load = [&] {
    BinaryReader in(dir / "state.bin", "RDTEST", 1);
    World fresh(scene);
    read_world_state(fresh, in);
  };
  save_with_radius(w.particles().props.radius_m.back());
  EXPECT_NO_THROW(load());  // control: the state as it is
  for (double r : {1e177, std::numeric_limits<double>::infinity(), std::nan(""), 0.0, -1e-3}) {
    save_with_radius(r);
    try {
      load();
      ADD_FAILURE() << "radius " << r << " was loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("radius out of range"), std::string::npos) << e.what();
    }
  }
  // Second finding of the same runs: a NaN position reached an integer cast (the surface strip's
  // column in simulation.cpp). The reader refuses any non-finite element state.
  const double x_kept = w.particles().state.x.front();
  w.particles().state.x.front() = std::nan("");
  save_with_radius(w.particles().props.radius_m.back());
  w.particles().state.x.front() = x_kept;
  try {
    load();
    ADD_FAILURE() << "a NaN position was loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite element state"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Finding (bed harness): a negative radius rate in the root state drove a root radius to -1e57 m
// during growth, which overflowed the root-soil search's cell span. The root-state reader refuses a
// radius target outside the scene's box or a negative rate.
TEST(FuzzFindings, CheckpointWithANegativeRootRadiusRateIsRefused) {
  const fs::path dir = test::temp_dir("fuzz-radius-rate");
  const SmallCheckpoint ck = small_checkpoint(dir);
  const SceneDef scene = small_scene();
  // Root state: chain (u64 n, n u32), bond shear (u64, n f64), radius targets, radius rates.
  const std::size_t n = ck.chain_length;
  const std::size_t target0 = ck.root_state_offset + (8 + 4 * n) + (8 + 8 * n) + 8;
  const std::size_t rate0 = target0 + 8 * n + 8;
  const fs::path bad = dir / "bad.rdck";
  for (const auto& [offset, value] : {std::pair{rate0, -1e61}, std::pair{rate0, std::nan("")},
                                      std::pair{target0, -1e-3}, std::pair{target0, 1e177}}) {
    fs::copy_file(ck.path, bad, fs::copy_options::overwrite_existing);
    patch_f64(bad, offset, value);
    try {
      Simulation(scene).load_checkpoint(bad);
      ADD_FAILURE() << "a root radius target or rate of " << value << " was loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("root radius target or rate out of range"), std::string::npos) << e.what();
    }
  }
  fs::copy_file(ck.path, bad, fs::copy_options::overwrite_existing);
  patch_f64(bad, rate0, 0.0);  // control: a rate of zero, and the same file, load
  EXPECT_NO_THROW(Simulation(scene).load_checkpoint(bad));
  fs::remove_all(dir);
}

// Found by the fault-injection script: the last byte of each snapshot disk was struct padding,
// written as whatever memory held, so two identical runs gave different snapshot files.
TEST(FuzzFindings, SnapshotDiskHasNoUninitialisedByte) {
  alignas(SnapshotDisk) unsigned char raw[sizeof(SnapshotDisk)];
  std::memset(raw, 0xAB, sizeof raw);
  auto* d = new (raw) SnapshotDisk{1.0f, 2.0f, 0.5f, DiskKind::Root, 0, 2};
  EXPECT_EQ(raw[sizeof raw - 1], 0) << "the last byte must be a zeroed member, not padding";
  d->~SnapshotDisk();
}

}  // namespace
}  // namespace rootdem
