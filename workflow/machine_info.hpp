#pragma once
// What machine a figure was measured on (benchmarks and report provenance).
#include <nlohmann/json.hpp>

namespace rootdem::workflow {

nlohmann::json machine_info();  // {cpu, cores, hostname, kernel}
double peak_rss_mb();           // VmHWM of this process

}  // namespace rootdem::workflow
