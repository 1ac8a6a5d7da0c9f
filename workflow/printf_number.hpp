#pragma once
// One number through a printf format ("%.3f", "%g"), for the report's and the checks' texts.
#include <cstdio>
#include <string>

namespace rootdem::workflow {

inline std::string printf_number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace rootdem::workflow
