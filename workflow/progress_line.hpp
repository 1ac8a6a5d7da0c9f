#pragma once
// One status line on stderr (phase, simulated time, steps/s, ETA), rewritten in place on a
// terminal and printed as plain lines otherwise; silent with --quiet.
#include <cstdio>
#include <string>
#include <unistd.h>

#include "sim/simulation.hpp"

namespace rootdem::workflow {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet, std::string label = "") : quiet_(quiet), label_(std::move(label)), tty_(::isatty(2)) {}
  void update(const Progress& p) {
    if (quiet_) return;
    const char* phase = p.phase == Phase::Consolidation ? "consolidation" : p.phase == Phase::Growth ? "growth" : "done";
    std::fprintf(stderr, "%s%s[%s] t_sim %.4f/%.4f s | %.0f steps/s | awake %zu | ETA %.0f s%s", tty_ ? "\r" : "",
                 label_.c_str(), phase, p.t_s, p.t_end_s, p.steps_per_s, p.awake, p.eta_s, tty_ ? "   " : "\n");
    std::fflush(stderr);
    dirty_ = tty_;
  }
  void finish() {
    if (dirty_) std::fputc('\n', stderr);
    dirty_ = false;
  }
  ~ProgressLine() { finish(); }

 private:
  bool quiet_;
  std::string label_;
  bool tty_;
  bool dirty_ = false;
};

}  // namespace rootdem::workflow
