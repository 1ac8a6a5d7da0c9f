#pragma once
// nlohmann/json as every part of rootdem includes it. Reading a missing key of a const object is
// undefined behaviour in the library once NDEBUG turns its assertions off: a report page once read
// garbage, and crashed now and then, where an ensemble had no tortuosity statistic. Here the
// assertion throws instead, so a read of what is not there is an internal error (exit status 4,
// "please report") in every build, found by the tests, never a silent wrong value. A lambda, so
// that the library's noexcept functions compile unchanged (an assertion there still terminates).
#include <stdexcept>

#ifdef JSON_ASSERT
#error "common/json.hpp must be the first to include nlohmann/json.hpp"
#endif
#define JSON_ASSERT(condition)                                                                              \
  ((condition) ? void(0) : [] { throw std::logic_error("a JSON value read where none is (missing key)"); }())

#include <nlohmann/json.hpp>

#include <cmath>

namespace rootdem {

// A measure as JSON: null where it could not be taken (JSON has no NaN).
inline nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace rootdem
