#pragma once
// The report's progress on stderr: one line per stage, "[report 3/8, 41 s] uniform ensemble ...",
// with the sweep runner's own run counter below it; silent with --quiet. Also times each stage
// for report.json.
#include <chrono>
#include <cstdio>
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

class ReportProgress {
 public:
  ReportProgress(bool quiet, int stages) : quiet_(quiet), stages_(stages), t0_(Clock::now()), stage_t0_(t0_) {}
  void begin(const std::string& stage) {
    end();
    ++index_;
    name_ = stage;
    stage_t0_ = Clock::now();
    if (!quiet_) std::fprintf(stderr, "[report %d/%d, %.0f s] %s\n", index_, stages_, elapsed_s(), stage.c_str());
  }
  // Closes the current stage and records its wall time.
  void end() {
    if (name_.empty()) return;
    times_.push_back({{"stage", name_}, {"wall_time_s", seconds_since(stage_t0_)}});
    name_.clear();
  }
  double elapsed_s() const { return seconds_since(t0_); }
  const nlohmann::json& stage_times() { end(); return times_; }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  bool quiet_;
  int stages_;
  int index_ = 0;
  Clock::time_point t0_, stage_t0_;
  std::string name_;
  nlohmann::json times_ = nlohmann::json::array();
};

}  // namespace rootdem::workflow
