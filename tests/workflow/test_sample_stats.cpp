// The benchmarks' sample summaries against hand-computed values.
#include <cmath>
#include <gtest/gtest.h>

#include "workflow/sample_stats.hpp"

namespace rootdem::workflow {

TEST(SampleStats, MedianOfOddAndEvenCountsAndOfNothing) {
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);  // (2 + 3) / 2, not the upper middle value 3
  EXPECT_DOUBLE_EQ(median({7}), 7);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(SampleStats, SummaryByHand) {
  // 1..20 shuffled: mean 10.5, median (10 + 11) / 2, p95 the value at rank floor(0.95 * 20) = 19 -> 20.
  std::vector<double> v;
  for (int k = 20; k >= 1; --k) v.push_back(k);
  const SampleSummary s = summarise(v);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  EXPECT_DOUBLE_EQ(s.median, 10.5);
  EXPECT_DOUBLE_EQ(s.p95, 20);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 20);
  // 40 values: rank floor(0.95 * 40) = 38 holds 39, below the maximum.
  v.clear();
  for (int k = 1; k <= 40; ++k) v.push_back(k);
  EXPECT_DOUBLE_EQ(summarise(v).p95, 39);
}

TEST(SampleStats, NoValuesIsAllZeroNotNaN) {
  const SampleSummary s = summarise({});
  EXPECT_EQ(s.mean, 0);
  EXPECT_EQ(s.median, 0);
  EXPECT_EQ(s.max, 0);
  EXPECT_EQ(to_json(s)["p95"], 0);
}

}  // namespace rootdem::workflow
