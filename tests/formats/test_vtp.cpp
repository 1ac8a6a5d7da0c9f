// VTK XML PolyData (sim/export_vtp.hpp): a snapshot written as .vtp parses back as valid PolyData
// with every disk, contact and force, the doubles exact; a .pvd lists the series; files that break
// the format (counts, offsets, encodings) are refused.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "sim/export_vtp.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem {
namespace {

Snapshot three_disks() {
  Snapshot s;
  s.t_sim_s = 0.125;
  s.t_exp_h = 113.125;
  s.box_width_mm = 10;
  s.box_height_mm = 8;
  s.thickness_mm = 10;
  const double xs[3] = {1.0 / 3.0, 2.2, 3.9};
  for (int i = 0; i < 3; ++i) {
    SnapshotDisk d;
    d.x_mm = xs[i] + 0.5;
    d.y_mm = 1.0 + 1e-12 * i;
    d.radius_mm = 1.0;
    d.vx_mm_s = 0.5f * float(i);
    d.spin_rad_s = -2.0f;
    d.mass_kg = 8.069e-5;
    d.size_class = static_cast<std::uint8_t>(i);
    d.kind = i == 2 ? DiskKind::Root : DiskKind::Soil;
    s.disks.push_back(d);
  }
  s.root_chain = {2};
  s.contacts.push_back({0, 1, 0.25f, -0.125f, ContactKind::SoilSoil, {0, 0, 0}});
  s.contacts.push_back({2, 1, 0.5f, 0.0625f, ContactKind::RootSoil, {0, 0, 0}});
  s.contacts.push_back({0, 2, 0.75f, 0.0f, ContactKind::Wall, {0, 0, 0}});  // floor under disk 0
  return s;
}

TEST(Vtp, SnapshotParsesBackAsPolyDataWithEveryField) {
  const auto dir = test::temp_dir("vtp");
  const Snapshot s = three_disks();
  write_vtp(s, dir / "a.vtp");
  const VtpPolyData v = read_vtp(dir / "a.vtp");
  ASSERT_EQ(v.points, 4u) << "three disks and the floor's contact point";
  ASSERT_EQ(v.lines, 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(v.point_xyz[3 * i], s.disks[i].x_mm);
    EXPECT_EQ(v.point_xyz[3 * i + 1], s.disks[i].y_mm) << "doubles are exact";
    EXPECT_EQ(v.point_xyz[3 * i + 2], 0.0);
    EXPECT_EQ(v.point_data.at("radius_mm").values[i], 1.0);
    EXPECT_EQ(v.point_data.at("mass_kg").values[i], 8.069e-5);
    EXPECT_EQ(v.point_data.at("velocity_mm_s").values[3 * i], s.disks[i].vx_mm_s);
    EXPECT_EQ(v.point_data.at("spin_rad_s").values[i], -2.0);
    EXPECT_EQ(v.point_data.at("size_class").values[i], i);
  }
  EXPECT_EQ(v.point_data.at("velocity_mm_s").components, 3);
  EXPECT_EQ(v.point_data.at("kind").values, (std::vector<double>{0, 0, 1, 2}));
  EXPECT_EQ(v.point_xyz[9], s.disks[0].x_mm) << "the floor contact point is under disk 0";
  EXPECT_EQ(v.point_xyz[10], 0.0);
  EXPECT_EQ(v.point_data.at("radius_mm").values[3], 0.0);
  EXPECT_EQ(v.connectivity, (std::vector<std::int64_t>{0, 1, 2, 1, 0, 3}));
  EXPECT_EQ(v.offsets, (std::vector<std::int64_t>{2, 4, 6}));
  EXPECT_EQ(v.cell_data.at("normal_N").values, (std::vector<double>{0.25, 0.5, 0.75}));
  EXPECT_EQ(v.cell_data.at("shear_N").values, (std::vector<double>{-0.125, 0.0625, 0.0}));
  EXPECT_EQ(v.cell_data.at("contact_kind").values, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(v.field_data.at("TimeValue").values, (std::vector<double>{0.125}));
  EXPECT_EQ(v.field_data.at("t_exp_h").values, (std::vector<double>{113.125}));
}

TEST(Vtp, EmptySnapshotIsValidPolyData) {
  const auto dir = test::temp_dir("vtp_empty");
  Snapshot s;
  s.box_width_mm = s.box_height_mm = 1;
  write_vtp(s, dir / "e.vtp");
  const VtpPolyData v = read_vtp(dir / "e.vtp");
  EXPECT_EQ(v.points, 0u);
  EXPECT_EQ(v.lines, 0u);
}

TEST(Vtp, PvdListsTheSeries) {
  const auto dir = test::temp_dir("pvd");
  write_pvd({{0.0, "t0.0000s_0.0h.vtp"}, {0.05, "t0.0500s_45.2h.vtp"}}, dir / "run.pvd");
  const auto e = read_pvd(dir / "run.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].time_s, 0.05);
  EXPECT_EQ(e[1].file, "t0.0500s_45.2h.vtp");
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

void expect_refused(const std::filesystem::path& dir, const std::string& text, const std::string& reason) {
  std::ofstream(dir / "bad.vtp") << text;
  try {
    read_vtp(dir / "bad.vtp");
    ADD_FAILURE() << "accepted: " << reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(Vtp, FilesThatBreakTheFormatAreRefused) {
  const auto dir = test::temp_dir("vtp_bad");
  write_vtp(three_disks(), dir / "a.vtp");
  const std::string good = read_text(dir / "a.vtp");
  expect_refused(dir, replaced(good, "NumberOfPoints=\"4\"", "NumberOfPoints=\"5\""), "values, expected");
  expect_refused(dir, replaced(good, "NumberOfLines=\"3\"", "NumberOfLines=\"2\""), "values, expected");
  expect_refused(dir, replaced(good, "type=\"PolyData\"", "type=\"UnstructuredGrid\""), "expected PolyData");
  expect_refused(dir, replaced(good, "LittleEndian", "BigEndian"), "byte_order");
  expect_refused(dir, replaced(good, "format=\"binary\"", "format=\"appended\""), "appended data is not read");
  expect_refused(dir, replaced(good, "type=\"Float64\" Name=\"radius_mm\"", "type=\"Float65\" Name=\"radius_mm\""),
                 "not a VTK type");
  expect_refused(dir, good.substr(0, good.size() / 2), "not XML");
  // Ascii arrays are read too (VTK writes either).
  const std::string ascii = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">"
                            "<PolyData><Piece NumberOfPoints=\"2\" NumberOfLines=\"1\"><PointData/><CellData/>"
                            "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0</DataArray></Points>"
                            "<Lines><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1</DataArray>"
                            "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines></Piece></PolyData></VTKFile>";
  std::ofstream(dir / "ascii.vtp") << ascii;
  EXPECT_EQ(read_vtp(dir / "ascii.vtp").connectivity, (std::vector<std::int64_t>{0, 1}));
  expect_refused(dir, replaced(ascii, ">0 1</DataArray>", ">0 2</DataArray>"), "point that does not exist");
  expect_refused(dir, replaced(ascii, ">2</DataArray>", ">1</DataArray>"), "offsets must rise");
}

}  // namespace
}  // namespace rootdem
