# Sourced by the coiling study's run scripts: `probe_runs BUILD_DIR OUT_DIR` sets up the probe on
# probe_bed.toml with one thread per run, and `run NAME ARGS…` makes one run (skipped when its JSON
# is already there, so an interrupted study resumes). `vacuum` empties the box of soil and gravity.
probe_runs() {
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  probe="$1/experiments/coiling_probe"
  out="$2"
  mkdir -p "$out"
  export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
  scene="$here/probe_bed.toml"
  vacuum=(--set soil.count=0 --set numerics.gravity_m_s2=0.0 --set consolidation.duration_s=0.0)
}
run() {  # name, extra args…
  local name="$1"; shift
  [ -s "$out/$name.json" ] && return 0
  echo "== $name"
  "$probe" "$scene" "$@" --out "$out/$name.json" --every-s 0.0005
}
