# Shared by the experiments that run `rootdem bench` over a grid of seeds and one scene setting
# (experiments/bench/consolidation_length.sh, experiments/stability/caged_disks.sh): where the
# binary and the work folder are, the machine's load around the runs, and which runs were refused.
# Source it from the repository root: `source experiments/lib/bench_grid.sh`.

# Sets `rootdem` (ROOTDEM, or the release build, built if missing) and `work` (the folder named by
# the variable $1, or a new temporary one), and prints the load average.
bench_grid_start() {
  rootdem=${ROOTDEM:-build/release/app/rootdem}
  [[ -x $rootdem ]] || scripts/build.sh release
  work=${!1:-$(mktemp -d)}
  mkdir -p "$work"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
}

# A run whose bed is refused (e.g. still above the box top) is a result too: names each log of
# "$work"/$1 that holds an error, with its last line.
bench_grid_refused() {
  local log
  for log in "$work"/$1; do
    if grep -q "error" "$log"; then echo "refused: $(basename "$log" .txt): $(tail -n 1 "$log")"; fi
  done
}

bench_grid_end() { echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"; }
