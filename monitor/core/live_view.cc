#include "monitor/core/live_view.h"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <system_error>

namespace roadrig::monitor {

namespace {

// `value` as %.<digits>f prints it (std::to_chars with a precision is printf's, digit for digit),
// right-aligned to `width` characters like %<width>.<digits>f.
std::string Fixed(double value, int digits, std::size_t width = 0) {
  char text[400];  // room for %.3f of the largest double
  const std::to_chars_result r =
      std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, digits);
  std::string out(text, r.ptr);
  if (out.size() < width) out.insert(0, width - out.size(), ' ');
  return out;
}

}  // namespace

std::string LiveLine(const LiveFigures& f, int bar_width) {
  const double fraction = f.duration_s > 0.0 ? std::clamp(f.t_s / f.duration_s, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(fraction * bar_width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(bar_width - filled), '-');
  std::string line = "t " + Fixed(f.t_s, 3) + "/" + Fixed(f.duration_s, 3) + " s [" + bar + "] " +
                     Fixed(100.0 * fraction, 0, 3) + "%  " + Fixed(f.steps_per_s, 0) +
                     " steps/s  " + Fixed(f.realtime_factor, 1) + "x RT  roll " +
                     Fixed(f.roll_deg, 2) + " pitch " + Fixed(f.pitch_deg, 2) + " yaw " +
                     Fixed(f.yaw_deg, 2) + " deg  ay " + Fixed(f.ay_m_per_s2, 2) + " m/s^2";
  if (!f.late.empty()) line += "  | " + f.late;
  return line;
}

}  // namespace roadrig::monitor
