#pragma once
// The Pareto front of configurations that cost time and make error: a point is on the front when no
// other point is at least as fast and at least as accurate, and strictly better in one of the two.
#include <cstddef>
#include <vector>

namespace rootdem::workflow {

struct CostError {
  double cost = 0;   // e.g. wall time (s)
  double error = 0;  // e.g. |Δ mean| in standard errors
};

// on_front[i] is true when point i is not dominated. Equal points are all on the front.
std::vector<bool> pareto_front(const std::vector<CostError>& points);

// How far point p is from the front: the error it makes beyond the most accurate front point that
// costs no more than it (0 on the front), and the cost ratio to the cheapest front point that is
// at least as accurate (1 on the front).
struct FrontDistance {
  double excess_error = 0;
  double cost_ratio = 1;
};
FrontDistance distance_to_front(const std::vector<CostError>& points, const std::vector<bool>& on_front,
                                std::size_t p);

}  // namespace rootdem::workflow
