#include "tests/fuzz/fuzz_support.hpp"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include "common/binary_io.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem::fuzz {

namespace fs = std::filesystem;

const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("rootdem-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return dir;
}

void write_bytes(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

fs::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path p = scratch_dir() / name;
  write_bytes(p, data, size);
  return p;
}

void write_container(const fs::path& path, std::string_view magic8, std::uint32_t version, const std::uint8_t* payload,
                     std::size_t size) {
  std::string magic(magic8);
  magic.resize(8, '\0');
  const std::uint64_t n = size;
  const std::uint64_t sum = fnv1a64(payload, size);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(magic.data(), 8);
  out.write(reinterpret_cast<const char*>(&version), sizeof version);
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(payload), static_cast<std::streamsize>(size));
  out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
}

void write_selected(const fs::path& path, std::string_view magic8, std::uint32_t version, const std::uint8_t* data,
                    std::size_t size) {
  if (data[0] & 1) {
    write_container(path, magic8, version, data + 1, size - 1);
  } else {
    write_bytes(path, data + 1, size - 1);
  }
}

SceneDef micro_scene() {
  std::vector<SceneOverride> o;
  for (const char* kv :
       {"box.width_mm=10.0", "box.height_mm=30.0", "box.generation_height_mm=30.0", "soil.count=8",
        "consolidation.duration_s=0.0005", "root.n0_x_mm=5.0", "root.n0_y_mm=12.0", "root.initial_elements=4",
        "root.zone_elements=[1, 1]", "growth.duration_s=0.0005", "output.times_s=[0.0, 0.0005]",
        "output.timeseries_every_s=0.0001", "output.checkpoint_every_s=0.0002", "numerics.threads=1"})
    o.push_back(parse_override(kv));
  return load_scene(fs::path(ROOTDEM_SOURCE_DIR) / "tests" / "scenes" / "tiny.toml", o);
}

}  // namespace rootdem::fuzz
