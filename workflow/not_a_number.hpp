#pragma once
// The value of a measure that could not be taken (too few points, no root): written as null to
// JSON and as an empty cell to CSV, never as a number.
#include <limits>

namespace rootdem::workflow {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace rootdem::workflow
