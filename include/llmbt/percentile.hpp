#pragma once
// The one quantile helper: recognition (robust heights and extents), the command line's
// timing figures and the benchmarks' medians all use it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace llmbt {

/// The q-quantile of `values` (q in [0, 1]): the element at rank round(q * (n - 1)), so 0.5 of
/// an even count is the upper middle. Reorders `values` (nth_element); 0 for none.
inline double percentile_in_place(std::vector<double>& values, double q) {
  if (values.empty()) return 0;
  const auto k =
      static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

/// The same, of a copy.
inline double percentile(std::vector<double> values, double q) {
  return percentile_in_place(values, q);
}

}  // namespace llmbt
