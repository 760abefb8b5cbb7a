// The monitor's status line: each of its figures, a bar that fills, late peers shown.
#include "monitor/core/live_view.h"

#include <gtest/gtest.h>

namespace roadrig::monitor {
namespace {

TEST(LiveLine, ShowsEveryFigure) {
  LiveFigures f;
  f.t_s = 1.5;
  f.duration_s = 6.0;
  f.steps_per_s = 9400;
  f.realtime_factor = 9.4;
  f.roll_deg = 1.06;
  f.pitch_deg = -0.08;
  f.yaw_deg = 12.345;
  f.ay_m_per_s2 = 3.61;
  EXPECT_EQ(LiveLine(f, 8),
            "t 1.500/6.000 s [##------]  25%  9400 steps/s  9.4x RT  roll 1.06 pitch -0.08 yaw "
            "12.35 deg  ay 3.61 m/s^2");
}

TEST(LiveLine, BarIsFullAtTheEndAndLatePeersAreNamed) {
  LiveFigures f;
  f.t_s = 6.0;
  f.duration_s = 6.0;
  f.late = "road late 1.2 s";
  const std::string line = LiveLine(f, 4);
  EXPECT_NE(line.find("[####] 100%"), std::string::npos) << line;
  EXPECT_NE(line.find("| road late 1.2 s"), std::string::npos) << line;
  f.t_s = 9.0;  // beyond the end: clamped
  EXPECT_NE(LiveLine(f, 4).find("[####] 100%"), std::string::npos);
}

}  // namespace
}  // namespace roadrig::monitor
