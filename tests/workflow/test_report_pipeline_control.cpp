// The controls of the consistency check photo_pipeline_vs_mask_dimension: on the photo-like frames
// of eight roots of different waviness the photo pipeline agrees with each root's exact mask (CI
// within ±0.02); paired with another root's mask — a pipeline that does not see what the mask
// holds — the check must fail. (Blur and noise are no negative control: the pipeline's D stays
// within 0.002 of the mask's up to a 2.5 px blur with 45 grey levels of noise.)
#include <gtest/gtest.h>

#include <cmath>

#include "workflow/report_checks.hpp"
#include "workflow/root_measure.hpp"

namespace rootdem::workflow {

namespace {

// A wavy root of 1 mm disks down a 60 mm × 80 mm box, in a bed of soil disks on a lattice.
Snapshot wavy_root(double amplitude_mm) {
  Snapshot s;
  s.box_width_mm = 60;
  s.box_height_mm = 80;
  s.surface_y_mm = 75;
  for (double y = 1.5; y < 74; y += 2.1)
    for (double x = 1.5; x < 59; x += 2.1) s.disks.push_back({float(x), float(y), 1.0f, DiskKind::Soil, 0, 0});
  for (int k = 0; k < 180; ++k) {
    const double y = 70 - 0.33 * k;
    const double x = 30 + amplitude_mm * std::sin(0.08 * k);
    s.root_chain.push_back(static_cast<std::uint32_t>(s.disks.size()));
    s.disks.push_back({float(x), float(y), k < 170 ? 1.0f : 0.5f, DiskKind::Root, 0, static_cast<std::uint8_t>(k < 170 ? 2 : 0)});
  }
  return s;
}

std::optional<double> d_of(const analysis::Analysis& a) {
  return a.measurement.box.has_estimate ? std::optional<double>(a.measurement.box.fractal_dimension) : std::nullopt;
}

// The report's rule (report_job.cpp): the CI of the mean difference within ±0.02.
Check pipeline_check(const std::vector<double>& diffs) {
  return ci_within("photo_pipeline_vs_mask_dimension", CheckKind::consistency, "", mean_ci(diffs), 0.0, 0.02);
}

}  // namespace

TEST(ReportChecks, PhotoPipelineCheckFailsOnAnotherRootsMask) {
  RendererPool pool;
  const double scale = 4.0;
  std::vector<double> photo, mask;
  for (double amplitude : {1.0, 2.0, 3.0, 4.5, 6.0, 8.0, 10.0, 12.0}) {
    const Snapshot s = wavy_root(amplitude);
    const auto m = d_of(analysis::analyze_pixels(pool.at(scale).mask(s), mask_options(scale)));
    const auto p = d_of(analysis::analyze_pixels(pool.at(scale).photo(s), photo_options(scale, 2.0)));
    ASSERT_TRUE(m && p);
    mask.push_back(*m);
    photo.push_back(*p);
  }
  std::vector<double> same, other;
  for (std::size_t k = 0; k < photo.size(); ++k) {
    same.push_back(photo[k] - mask[k]);
    other.push_back(photo[k] - mask[(k + 1) % mask.size()]);
  }
  const Check good = pipeline_check(same);
  const Check bad = pipeline_check(other);
  EXPECT_EQ(good.passed(), std::optional<bool>(true)) << "own masks: " << mean_ci(same).mean << " ± " << mean_ci(same).ci95_half.value_or(-1);
  EXPECT_EQ(bad.passed(), std::optional<bool>(false)) << "other masks: " << mean_ci(other).mean << " ± " << mean_ci(other).ci95_half.value_or(-1);
  std::printf("  photo − own mask %.4f ± %.4f; photo − another's mask %.4f ± %.4f (%zu roots)\n", mean_ci(same).mean,
              mean_ci(same).ci95_half.value_or(0), mean_ci(other).mean, mean_ci(other).ci95_half.value_or(0), photo.size());
}

}  // namespace rootdem::workflow
