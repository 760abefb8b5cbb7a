#include "monitor/core/live_view.h"

#include <algorithm>
#include <cstdio>

namespace roadrig::monitor {

std::string LiveLine(const LiveFigures& f, int bar_width) {
  const double fraction = f.duration_s > 0.0 ? std::clamp(f.t_s / f.duration_s, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(fraction * bar_width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(bar_width - filled), '-');
  char text[256];
  std::snprintf(text, sizeof text,
                "t %.3f/%.3f s [%s] %3.0f%%  %.0f steps/s  %.1fx RT  roll %.2f pitch %.2f yaw "
                "%.2f deg  ay %.2f m/s^2",
                f.t_s, f.duration_s, bar.c_str(), 100.0 * fraction, f.steps_per_s,
                f.realtime_factor, f.roll_deg, f.pitch_deg, f.yaw_deg, f.ay_m_per_s2);
  std::string line = text;
  if (!f.late.empty()) line += "  | " + f.late;
  return line;
}

}  // namespace roadrig::monitor
