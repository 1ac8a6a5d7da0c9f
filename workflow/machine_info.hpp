#pragma once
// What machine a figure was measured on (benchmarks and report provenance).
#include "common/json.hpp"

namespace rootdem::workflow {

nlohmann::json machine_info();  // {cpu, cores, hostname, kernel}
double peak_rss_mb();           // VmHWM of this process
double resident_mb();           // resident set of this process now
// CPU time of the whole process (all its threads, llvmpipe's and OpenMP's included), ms: a busy
// machine distorts it far less than wall time.
double process_cpu_ms();

}  // namespace rootdem::workflow
