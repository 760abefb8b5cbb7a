#include "cli/progress.h"

#include <cstdio>

#include "sim/run.h"

namespace roadrig::cli {

Progress::Progress(double total_s, bool enabled)
    : total_s_(total_s),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::Update(double t_s) {
  if (!enabled_) {
    // Quiet, or no terminal: still a plain line every 30 s for a run that will take more than a
    // minute (estimated from its pace after 5 s), so that a long run is never silent.
    if ((++calls_ & 1023) != 0) return;  // the clock read only now and then
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (wall < 5.0 || now < next_line_ || !(t_s > 0.0)) return;
    const double left = wall * (total_s_ - t_s) / t_s;
    if (wall + left < 60.0) return;
    next_line_ = now + std::chrono::seconds(30);
    std::fprintf(stderr, "roadrig run: t = %.2f / %.2f s (%.1f%%), about %.0f s left\n", t_s,
                 total_s_, total_s_ > 0.0 ? 100.0 * t_s / total_s_ : 100.0, left);
    std::fflush(stderr);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) {
    return;
  }
  last_ = now;
  shown_ = true;
  const double fraction = total_s_ > 0.0 ? t_s / total_s_ : 1.0;
  const int width = 40;
  const int filled = static_cast<int>(fraction * width);
  std::fprintf(stderr, "\r[");
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : ' ', stderr);
  std::fprintf(stderr, "] %5.1f%%  t = %.2f / %.2f s", 100.0 * fraction, t_s, total_s_);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (!shown_) return;
  std::fprintf(stderr, "\r%80s\r", "");
  std::fflush(stderr);
}

void PrintMetricsTable(const plant::Metrics& metrics) {
  std::printf("%-26s %s\n", "metric", "value");
  for (const auto& [name, value] : sim::MetricRows(metrics)) {
    std::printf("%-26s %.6f\n", name.c_str(), value);
  }
}

}  // namespace roadrig::cli
