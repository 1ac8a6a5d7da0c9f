#pragma once
// Summaries of a sample of measurements (timings, sizes): the median and the benchmark's
// mean / median / 95th percentile / extremes. Ensemble means with intervals are ensemble_stats.hpp.
#include "common/json.hpp"
#include <vector>

namespace rootdem::workflow {

// The middle value, or the mean of the two middle values of an even count; NaN for no values.
double median(std::vector<double> values);

struct SampleSummary {
  double mean = 0, median = 0, p95 = 0, min = 0, max = 0;  // all 0 for no values
};

// p95 is the value at rank floor(0.95 n) of the sorted sample (the largest for n < 20).
SampleSummary summarise(std::vector<double> values);

// {mean, median, p95, min, max}
nlohmann::json to_json(const SampleSummary& s);

}  // namespace rootdem::workflow
