#pragma once
// How a sweep shares the machine's cores among its concurrent runs (decisions only, no processes,
// so the policy is unit-tested by replaying schedules rather than by timing).
//
// Two rules: queued runs start longest first (a run that must consolidate its bed before one whose
// bed is cached), and the cores are split among the runs going at every start and end, so a core
// freed by a finished run goes to those still running instead of idling. Results do not depend
// on a run's thread count, so a run's threads may change while it runs.
#include <cstddef>
#include <vector>

namespace rootdem::workflow {

// Threads of each of `running` runs, in the order they started, sharing `cores` cores: cores /
// running each, the remainder one each to the earliest started (they finish first); at least one
// thread per run when runs outnumber cores.
std::vector<int> share_cores(int cores, std::size_t running);

// Queue order, longest first: indices of `needs_bed` (true: the run consolidates its bed) with the
// bed-building runs first, the plan's order kept within each group.
std::vector<std::size_t> longest_first(const std::vector<bool>& needs_bed);

}  // namespace rootdem::workflow
