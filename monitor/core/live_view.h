#pragma once
// The monitor's live view of a run: one status line (simulation time, a progress bar, steps per
// second, real-time factor, roll, pitch, yaw, lateral acceleration, and any peer that is late).
// Pure text; the monitor process decides where it goes and how often (at most 10 a second on a
// terminal, redrawn in place; a plain line every second in a log).

#include <string>

namespace roadrig::monitor {

struct LiveFigures {
  double t_s = 0.0;
  double duration_s = 0.0;
  double steps_per_s = 0.0;
  double realtime_factor = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  double ay_m_per_s2 = 0.0;
  std::string late;  ///< e.g. "road late 1.2 s"; empty when every peer keeps up
};

/// "t 2.500/6.000 s [########------------]  42%  9400 steps/s  9.4x RT  roll 1.06 pitch 0.08
/// yaw 12.34 deg  ay 3.61 m/s^2" and, when a peer is late, "  | road late 1.2 s".
std::string LiveLine(const LiveFigures& f, int bar_width = 20);

}  // namespace roadrig::monitor
