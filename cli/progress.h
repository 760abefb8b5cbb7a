#pragma once
// A progress bar on a terminal, for runs that take longer than a second; quiet or without a
// terminal, a plain line every 30 s for a run that will take more than a minute.

#include <chrono>

#include "plant/core/metrics.h"

namespace roadrig::cli {

class Progress {
 public:
  /// `enabled`: standard error is a terminal and the user did not ask for quiet.
  Progress(double total_s, bool enabled);
  /// Simulation time reached; redraws at most 10 times a second, from 1 s of wall time on.
  void Update(double t_s);
  /// Clears the bar.
  void Finish();

 private:
  double total_s_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  std::chrono::steady_clock::time_point next_line_;  // quiet: the next plain line, at the earliest
  unsigned calls_ = 0;
};

/// The section-9 metrics as a two-column table on standard output.
void PrintMetricsTable(const plant::Metrics& metrics);

}  // namespace roadrig::cli
