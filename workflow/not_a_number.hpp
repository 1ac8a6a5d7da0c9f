#pragma once
// The value of a measure that could not be taken (too few points, no root); `finite_or_null`
// (common/json.hpp) writes it to JSON as null.
#include <limits>

namespace rootdem::workflow {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace rootdem::workflow
