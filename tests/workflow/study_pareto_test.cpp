// The Pareto-front extraction on cases whose front is known by hand.
#include <gtest/gtest.h>

#include "workflow/pareto.hpp"

namespace rootdem::workflow {

TEST(ParetoFront, TradeOffCurveIsAllFront) {
  // error = 1 / cost: every point is the best at its cost.
  std::vector<CostError> p;
  for (double c : {1.0, 2.0, 4.0, 8.0}) p.push_back({c, 1.0 / c});
  for (bool f : pareto_front(p)) EXPECT_TRUE(f);
}

TEST(ParetoFront, DominatedPointsAreOff) {
  const std::vector<CostError> p{{1, 5}, {2, 2}, {3, 3}, {4, 1}, {5, 1}, {2, 4}};
  const std::vector<bool> expected{true, true, false, true, false, false};
  EXPECT_EQ(pareto_front(p), expected);
}

TEST(ParetoFront, TiesAndSinglePoints) {
  EXPECT_EQ(pareto_front({{1, 1}}), std::vector<bool>{true});
  EXPECT_EQ(pareto_front({{1, 1}, {1, 1}}), (std::vector<bool>{true, true}));
  // Same cost, worse error: dominated; same error, higher cost: dominated.
  EXPECT_EQ(pareto_front({{1, 1}, {1, 2}, {3, 1}}), (std::vector<bool>{true, false, false}));
  EXPECT_TRUE(pareto_front({}).empty());
}

TEST(ParetoFront, DistanceOfADominatedPoint) {
  const std::vector<CostError> p{{1, 4}, {2, 1}, {4, 0}, {3, 3}};
  const auto f = pareto_front(p);
  ASSERT_FALSE(f[3]);
  const FrontDistance d = distance_to_front(p, f, 3);
  EXPECT_DOUBLE_EQ(d.excess_error, 2.0);  // front point (2, 1) costs less and errs 2 less
  EXPECT_DOUBLE_EQ(d.cost_ratio, 1.5);    // cheapest front point with error <= 3 costs 2
  const FrontDistance on = distance_to_front(p, f, 1);
  EXPECT_DOUBLE_EQ(on.excess_error, 0.0);
  EXPECT_DOUBLE_EQ(on.cost_ratio, 1.0);
}

}  // namespace rootdem::workflow
