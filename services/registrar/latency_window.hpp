#pragma once
// The last N latencies of something, and their percentiles: what radreg/status reports of the
// time from an epoch's close to its estimate's publication.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace radreg::registrar {

class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t size) : values_(size) {}
  void add(double value) {
    values_[next_] = value;
    next_ = (next_ + 1) % values_.size();
    count_ = std::min(count_ + 1, values_.size());
  }
  // The p-quantile (0..1, nearest rank) of what the window holds; 0 while it is empty.
  double percentile(double p) const {
    if (count_ == 0) return 0.0;
    std::vector<double> v(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(count_));
    const auto rank = static_cast<std::size_t>(std::min<double>(
        static_cast<double>(count_ - 1), std::ceil(p * static_cast<double>(count_)) - 1.0));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
    return v[rank];
  }

 private:
  std::vector<double> values_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace radreg::registrar
