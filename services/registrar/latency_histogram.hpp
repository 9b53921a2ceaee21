#pragma once
// Every latency since start counted in fixed buckets, as Prometheus histograms are: cumulative
// counts per upper bound, their sum and their count. Unlike the window's p99, these add up
// across registrars and over time (rate() of the buckets gives any period's quantiles).

#include <array>
#include <cstdint>

namespace radreg::registrar {

class LatencyHistogram {
 public:
  // Upper bounds in seconds; +Inf is implicit (it is the count).
  static constexpr std::array<double, 12> kBoundsS = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                      0.1,   0.25,   0.5,   1.0,  2.5,   5.0};
  void add(double seconds) {
    for (std::size_t i = 0; i < kBoundsS.size(); ++i)
      if (seconds <= kBoundsS[i]) ++cumulative_[i];
    sum_s_ += seconds;
    ++count_;
  }
  // Latencies at most kBoundsS[i].
  const std::array<std::uint64_t, kBoundsS.size()>& cumulative_counts() const {
    return cumulative_;
  }
  double sum_s() const { return sum_s_; }
  std::uint64_t count() const { return count_; }

 private:
  std::array<std::uint64_t, kBoundsS.size()> cumulative_{};
  double sum_s_ = 0.0;
  std::uint64_t count_ = 0;
};

}  // namespace radreg::registrar
