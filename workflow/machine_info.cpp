#include "workflow/machine_info.hpp"

#include <fstream>
#include <string>
#include <sys/utsname.h>
#include <thread>

namespace rootdem::workflow {

nlohmann::json machine_info() {
  nlohmann::json j;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      j["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  j["cores"] = std::thread::hardware_concurrency();
  utsname u{};
  if (uname(&u) == 0) {
    j["hostname"] = u.nodename;
    j["kernel"] = std::string(u.sysname) + " " + u.release;
  }
  return j;
}

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

}  // namespace rootdem::workflow
