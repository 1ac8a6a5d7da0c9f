#include "workflow/sweep_runner_cores.hpp"

#include <algorithm>
#include <numeric>

namespace rootdem::workflow {

std::vector<int> share_cores(int cores, std::size_t running) {
  std::vector<int> threads(running, 1);
  if (running == 0 || cores <= static_cast<int>(running)) return threads;
  const int n = static_cast<int>(running);
  for (int k = 0; k < n; ++k) threads[static_cast<std::size_t>(k)] = cores / n + (k < cores % n ? 1 : 0);
  return threads;
}

std::vector<std::size_t> longest_first(const std::vector<bool>& needs_bed) {
  std::vector<std::size_t> order(needs_bed.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_partition(order.begin(), order.end(), [&](std::size_t k) { return needs_bed[k]; });
  return order;
}

}  // namespace rootdem::workflow
