#pragma once
// Shared by the fuzz harnesses: readers that take a path get the input through a file in a
// private temporary directory, and checksummed containers can be rebuilt around a fuzzed payload
// so the fuzzer reaches the payload parsers instead of dying on the checksum.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "sim/scene.hpp"

namespace rootdem::fuzz {

// A directory of this process's own (under $TMPDIR), removed at exit.
const std::filesystem::path& scratch_dir();

// Writes the bytes to `path` (plainly: the harness is the only reader).
void write_bytes(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size);
// Writes the bytes to scratch_dir()/name and returns the path.
std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size);

// Writes a rootdem container (common/binary_io.hpp) with a valid header and checksum around
// `payload` to `path`.
void write_container(const std::filesystem::path& path, std::string_view magic8, std::uint32_t version,
                     const std::uint8_t* payload, std::size_t size);

// The container harnesses' input (selector byte first): odd, the rest is a payload wrapped here in
// a valid container; even, the rest is the whole file. `size` >= 1.
void write_selected(const std::filesystem::path& path, std::string_view magic8, std::uint32_t version,
                    const std::uint8_t* data, std::size_t size);

// The tiny test scene shrunk to 8 disks in a 10 × 30 mm box, 20 steps of consolidation (the
// disks have barely begun to fall) and 20 of growth: cheap enough to build, consolidate and step
// on every input.
SceneDef micro_scene();

}  // namespace rootdem::fuzz
