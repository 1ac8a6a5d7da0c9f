#include "workflow/pareto.hpp"

#include <algorithm>
#include <limits>

namespace rootdem::workflow {

std::vector<bool> pareto_front(const std::vector<CostError>& pts) {
  std::vector<bool> front(pts.size(), true);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size() && front[i]; ++j) {
      const bool no_worse = pts[j].cost <= pts[i].cost && pts[j].error <= pts[i].error;
      const bool better = pts[j].cost < pts[i].cost || pts[j].error < pts[i].error;
      if (j != i && no_worse && better) front[i] = false;
    }
  return front;
}

FrontDistance distance_to_front(const std::vector<CostError>& pts, const std::vector<bool>& front, std::size_t p) {
  FrontDistance d;
  if (front[p]) return d;
  double best_error = std::numeric_limits<double>::infinity();
  double cheapest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!front[i]) continue;
    if (pts[i].cost <= pts[p].cost) best_error = std::min(best_error, pts[i].error);
    if (pts[i].error <= pts[p].error) cheapest = std::min(cheapest, pts[i].cost);
  }
  // A dominated point always has a front point no costlier and no less accurate.
  d.excess_error = std::max(0.0, pts[p].error - best_error);
  d.cost_ratio = pts[p].cost > 0 && cheapest < std::numeric_limits<double>::infinity() ? pts[p].cost / cheapest : 1.0;
  return d;
}

}  // namespace rootdem::workflow
