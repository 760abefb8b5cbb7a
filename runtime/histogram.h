#pragma once
// A fixed-size histogram of durations (compute times, latencies): no allocation after
// construction, so a process can count every step of a long run in flat memory. Bins are 1 us
// wide up to 10 ms and 1 ms wide up to 10 s (longer goes to the last bin); quantiles are the
// upper edge of their bin, so they never understate. The maximum is exact. And the coarser bins
// of the plant's end-of-run report, written here once for the plant and the monitor.

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace roadrig::node {

/// Upper edges (us) of the bins of the plant's report (msg::PlantReport lateness_bins and
/// compute_bins, idl/roadrig.idl) and of their histograms in summary.json: bin i counts the
/// durations below edge i (and at or above edge i - 1); the last bin, kReportBinEdgesUs.size(),
/// everything at or above the last edge. Each edge is a bin edge of DurationHistogram.
inline constexpr std::array<std::int64_t, 15> kReportBinEdgesUs = {
    1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 100000, 1000000};
/// Number of report bins: one per edge and one beyond the last.
inline constexpr std::size_t kReportBins = kReportBinEdgesUs.size() + 1;

/// The key of report bin `i` (< kReportBins) in summary.json: "<" and its edge ("<1", "<2", ...
/// "<1000000"), the last bin ">=" and the last edge (">=1000000"). Allocates: not real-time safe.
inline std::string ReportBinLabel(std::size_t i) {
  const bool last = i + 1 >= kReportBins;
  std::string label(last ? ">=" : "<");
  label += std::to_string(last ? kReportBinEdgesUs.back() : kReportBinEdgesUs[i]);
  return label;
}

class DurationHistogram {
 public:
  static constexpr int kFineBins = 10000;   // 1 us each: 0 to 10 ms
  static constexpr int kCoarseBins = 9990;  // 1 ms each: 10 ms to 10 s

  void Add(std::chrono::nanoseconds d) {
    const std::int64_t ns = std::max<std::int64_t>(d.count(), 0);
    const std::int64_t us = ns / 1000;
    const std::int64_t bin = us < kFineBins
                                 ? us
                                 : std::min<std::int64_t>(kFineBins + (us - kFineBins) / 1000,
                                                          kFineBins + kCoarseBins - 1);
    ++bins_[static_cast<std::size_t>(bin)];
    ++count_;
    max_ns_ = std::max(max_ns_, ns);
  }

  std::uint64_t count() const { return count_; }

  /// Durations counted that were shorter than `us` microseconds (`us` a bin edge: whole
  /// microseconds up to 10 ms, whole milliseconds beyond).
  std::uint64_t CountBelowUs(std::int64_t us) const {
    const std::int64_t end =
        us <= kFineBins
            ? std::max<std::int64_t>(us, 0)
            : std::min<std::int64_t>(kFineBins + (us - kFineBins) / 1000, kFineBins + kCoarseBins);
    std::uint64_t n = 0;
    for (std::int64_t b = 0; b < end; ++b) n += bins_[static_cast<std::size_t>(b)];
    return n;
  }
  double MaxUs() const { return static_cast<double>(max_ns_) / 1e3; }

  /// The q-quantile (0 < q <= 1) in microseconds: the upper edge of the bin where the running
  /// count reaches q * count; 0 when empty.
  double QuantileUs(double q) const {
    if (count_ == 0) return 0.0;
    const double want = q * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b) {
      seen += bins_[b];
      if (static_cast<double>(seen) >= want) {
        const auto i = static_cast<std::int64_t>(b);
        const std::int64_t upper_us =
            i < kFineBins ? i + 1 : kFineBins + (i - kFineBins + 1) * 1000;
        return std::min(static_cast<double>(upper_us), MaxUs());
      }
    }
    return MaxUs();
  }

 private:
  std::array<std::uint32_t, kFineBins + kCoarseBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace roadrig::node
