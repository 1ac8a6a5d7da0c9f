// The penetrometer probe's geometry and contact (sim/penetrometer_probe.hpp) and the scene keys the
// validation report adds: [scene] kind, [penetrometer], [controls] ([[calibration]]: test_scene_toml.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "sim/penetrometer_probe.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem {

namespace {

PenetrometerDef probe_1mm(ProbeTip tip) {
  PenetrometerDef d;
  d.diameter_m = 1e-3;
  d.tip = tip;
  d.cone_semi_angle_deg = 45.0;  // shoulders 0.5 mm above the apex: easy to reason about
  return d;
}

std::string probe_error_of(const std::string& text) {
  try {
    parse_scene_text(text, "bad.toml", {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ProbeOutline, ConeAndFlatHaveTheirTipEdges) {
  const ProbeOutline cone = probe_outline(probe_1mm(ProbeTip::cone), 0.01, 0.02, 0.05);
  ASSERT_EQ(cone.x.size(), 5u);
  EXPECT_DOUBLE_EQ(cone.y[0], 0.02);                 // apex
  EXPECT_NEAR(cone.y[1], 0.02 + 0.5e-3, 1e-12);      // shoulder at 45°
  EXPECT_EQ(std::count(cone.tip_edge.begin(), cone.tip_edge.end(), true), 2);
  const ProbeOutline flat = probe_outline(probe_1mm(ProbeTip::flat), 0.01, 0.02, 0.05);
  ASSERT_EQ(flat.x.size(), 4u);
  EXPECT_EQ(std::count(flat.tip_edge.begin(), flat.tip_edge.end(), true), 1);
}

TEST(ProbeOutline, ContactBelowTheApexPushesStraightDown) {
  const ProbeOutline o = probe_outline(probe_1mm(ProbeTip::cone), 0.0, 0.0, 0.05);
  // A disk of radius 0.3 mm whose centre is 0.2 mm below the apex: overlap 0.1 mm, normal up.
  const OutlineContact c = outline_contact(o, 0.0, -0.2e-3, 0.3e-3);
  EXPECT_NEAR(c.overlap_m, 0.1e-3, 1e-12);
  EXPECT_NEAR(c.nx, 0.0, 1e-12);
  EXPECT_NEAR(c.ny, 1.0, 1e-12);
  EXPECT_TRUE(c.on_tip);
}

TEST(ProbeOutline, ContactOnAConeFaceIsNormalToIt) {
  const ProbeOutline o = probe_outline(probe_1mm(ProbeTip::cone), 0.0, 0.0, 0.05);
  // The right face runs from (0, 0) to (0.5, 0.5) mm; its outward normal is (1, −1)/√2.
  const double d = 0.25e-3;  // centre 0.25 mm off the face's midpoint
  const double cx = 0.25e-3 + d / std::sqrt(2.0), cy = 0.25e-3 - d / std::sqrt(2.0);
  const OutlineContact c = outline_contact(o, cx, cy, 0.3e-3);
  EXPECT_NEAR(c.overlap_m, 0.05e-3, 1e-12);
  EXPECT_NEAR(c.nx, -1.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(c.ny, 1.0 / std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(c.on_tip);
}

TEST(ProbeOutline, ContactOnTheShaftIsHorizontalAndNotTip) {
  const ProbeOutline o = probe_outline(probe_1mm(ProbeTip::cone), 0.0, 0.0, 0.05);
  const OutlineContact c = outline_contact(o, 0.5e-3 + 0.25e-3, 10e-3, 0.3e-3);
  EXPECT_NEAR(c.overlap_m, 0.05e-3, 1e-12);
  EXPECT_NEAR(c.nx, -1.0, 1e-12);
  EXPECT_NEAR(c.ny, 0.0, 1e-12);
  EXPECT_FALSE(c.on_tip);
  EXPECT_LT(outline_contact(o, 2e-3, 10e-3, 0.3e-3).overlap_m, 0.0);  // well clear: no contact
}

TEST(ProbeOutline, ACentreInsideTheProbeIsPushedOutThroughTheNearestEdge) {
  const ProbeOutline o = probe_outline(probe_1mm(ProbeTip::flat), 0.0, 0.0, 0.05);
  // 0.1 mm inside the flat end: overlap r + 0.1 mm, pushed down (normal into the probe = up).
  const OutlineContact c = outline_contact(o, 0.0, 0.1e-3, 0.3e-3);
  EXPECT_NEAR(c.overlap_m, 0.4e-3, 1e-12);
  EXPECT_NEAR(c.ny, 1.0, 1e-12);
  EXPECT_TRUE(c.on_tip);
}

TEST(PenetrometerScene, KindProbeAndControlsAreRead) {
  const SceneDef s = parse_scene_text(
      "[scene]\nkind = \"penetrometer\"\n[penetrometer]\ndiameter_mm = 10.0\ntip = \"flat\"\nspeed_mm_s = 70.0\nmu = 0.025\n"
      "axis_x_mm = 50.0\nmax_depth_mm = 120.0\n[controls]\ngravity_after_consolidation = false\nroot_soil_contacts = false\n",
      "p.toml", {});
  EXPECT_EQ(s.kind, SceneKind::penetrometer);
  EXPECT_DOUBLE_EQ(s.penetrometer.diameter_m, 10e-3);
  EXPECT_EQ(s.penetrometer.tip, ProbeTip::flat);
  EXPECT_DOUBLE_EQ(s.penetrometer.speed_m_s, 0.070);
  EXPECT_DOUBLE_EQ(s.penetrometer.mu, 0.025);
  EXPECT_DOUBLE_EQ(s.penetrometer.axis_x_m, 0.050);
  EXPECT_DOUBLE_EQ(s.penetrometer.max_depth_m, 0.120);
  EXPECT_FALSE(s.controls.gravity_after_consolidation);
  EXPECT_FALSE(s.controls.root_soil_contacts);
  const SceneDef d = parse_scene_text("", "d.toml", {});
  EXPECT_EQ(d.kind, SceneKind::root);
  EXPECT_TRUE(d.controls.gravity_after_consolidation && d.controls.root_soil_contacts);
  EXPECT_LT(d.penetrometer.axis_x_m, 0.0);  // the root's line
}

TEST(PenetrometerScene, BadProbeKeysAreRefused) {
  EXPECT_NE(probe_error_of("[scene]\nkind = \"cone\"\n").find("allowed \"root\", \"penetrometer\""), std::string::npos);
  EXPECT_NE(probe_error_of("[penetrometer]\ndiameter_mm = 0.0\n").find("diameter_mm"), std::string::npos);
  EXPECT_NE(probe_error_of("[penetrometer]\ntip = \"round\"\n").find("\"cone\", \"flat\""), std::string::npos);
  EXPECT_NE(probe_error_of("[penetrometer]\nspeed_mm_s = -1.0\n").find("speed_mm_s"), std::string::npos);
  EXPECT_NE(probe_error_of("[penetrometer]\nwidth_mm = 1.0\n").find("unknown key 'width_mm'"), std::string::npos);
  EXPECT_NE(probe_error_of("[controls]\ngravity = false\n").find("unknown key 'gravity'"), std::string::npos);
}

}  // namespace rootdem
