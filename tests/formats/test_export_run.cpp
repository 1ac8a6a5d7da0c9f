// `rootdem export` (sim/export_run.hpp): every snapshot or the one at --time, in each format, with
// a .pvd for the VTK series; nothing is written when a request cannot be met.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "sim/export_run.hpp"
#include "sim/export_vtp.hpp"
#include "sim/lammps_data.hpp"
#include "sim/snapshot_io.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

namespace fs = std::filesystem;

fs::path make_run(const fs::path& dir) {
  for (double t : {0.0, 0.05, 0.1}) {
    Snapshot s;
    s.t_sim_s = t;
    s.t_exp_h = t * 905;
    s.box_width_mm = s.box_height_mm = 10;
    s.thickness_mm = 10;
    for (int i = 0; i < 3; ++i) {
      SnapshotDisk d;
      d.x_mm = 2 + 2 * i;
      d.y_mm = 1;
      d.radius_mm = 1;
      d.mass_kg = 8.0689e-5;
      s.disks.push_back(d);
    }
    s.contacts.push_back({0, 1, 0.1f, 0, ContactKind::SoilSoil, {0, 0, 0}});
    save_snapshot(s, dir / "run" / "snapshots" / (snapshot_stem(s) + ".snap"));
  }
  return dir / "run";
}

TEST(ExportRun, EveryFormatEverySnapshot) {
  const auto dir = test::temp_dir("export_run");
  const fs::path run = make_run(dir);
  const auto vtp = export_run(run, ExportFormat::Vtp, std::nullopt, dir / "vtp");
  ASSERT_EQ(vtp.size(), 3u);
  const auto series = read_pvd(dir / "vtp" / "run.pvd");
  ASSERT_EQ(series.size(), 3u);
  EXPECT_EQ(series[1].file, "t0.0500s_45.2h.vtp");
  EXPECT_EQ(read_vtp(dir / "vtp" / series[2].file).lines, 1u);
  const auto lmp = export_run(run, ExportFormat::LammpsData, std::nullopt, dir / "lmp");
  ASSERT_EQ(lmp.size(), 3u);
  EXPECT_EQ(read_lammps_data(lmp[0].files[0]).atoms.size(), 3u);
  const auto csv = export_run(run, ExportFormat::Csv, std::nullopt, dir / "csv");
  EXPECT_EQ(csv[2].files.size(), 3u);
}

TEST(ExportRun, TimeSelectsOneSnapshotWithinHalfAMicrosecond) {
  const auto dir = test::temp_dir("export_time");
  const fs::path run = make_run(dir);
  const auto one = export_run(run, ExportFormat::LammpsData, 0.05 + 1e-7, dir / "one");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].files[0].filename(), "t0.0500s_45.2h.data");
  try {
    export_run(run, ExportFormat::Vtp, 0.07, dir / "none");
    ADD_FAILURE() << "no snapshot at 0.07 s";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed 0, 0.05, 0.1 s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "none"));
  EXPECT_THROW(parse_export_format("xyz"), InputError);
}

TEST(ExportRun, Version1SnapshotsCannotBecomeLammpsData) {
  const auto dir = test::temp_dir("export_v1");
  fs::create_directories(dir / "run" / "snapshots");
  fs::copy_file(fs::path(ROOTDEM_SOURCE_DIR) / "tests/render/data/snapshot_v1.snap", dir / "run" / "snapshots" / "old.snap");
  try {
    export_run(dir / "run", ExportFormat::LammpsData, std::nullopt, dir / "out");
    ADD_FAILURE() << "exported a snapshot without masses";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old.snap: snapshot format version 1 carries no masses"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  // Positions and radii are all a VTK file needs.
  EXPECT_EQ(export_run(dir / "run", ExportFormat::Vtp, std::nullopt, dir / "vtp").size(), 1u);
  EXPECT_THROW(export_run(dir / "missing", ExportFormat::Csv, std::nullopt, dir / "x"), InputError);
}

}  // namespace
}  // namespace rootdem
