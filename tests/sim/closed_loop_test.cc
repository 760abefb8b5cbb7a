// The closed-loop driver on the ISO 3888-1 double lane change (docs/model.md 8.4): the whole
// vehicle (width b, axle to axle) stays inside the lanes at 60 km/h with the Table P vehicle,
// seeing the state one exchange step late (docs/model.md 10); and the highest entry speed, in 5
// km/h steps, at which it still does with the same tuning.

#include "sim/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "monitor/core/csv_format.h"
#include "scenario/scenario.h"
#include "sim/run.h"
#include "tests/support/test_support.h"

namespace roadrig::sim {
namespace {

const std::string kScenario = testing::SourcePath("scenarios/dlc_closed_loop_60kph.yaml");

struct LaneResult {
  double worst_m = -std::numeric_limits<double>::infinity();  // > 0: outside a lane
  double max_ay = 0.0;
  double end_x = 0.0;
};

// Drives the shipped closed-loop scenario at `speed_kph`, checking the footprint every 1 ms.
LaneResult Drive(double speed_kph) {
  const double speed = speed_kph / 3.6;
  const scenario::Scenario s = scenario::LoadScenario(
      kScenario, {"speed_mps=" + monitor::FormatDouble(speed), "output_interval_ms=1",
                  // long enough to leave the track at any of the speeds tried
                  "duration_s=" + monitor::FormatDouble(std::ceil(135.0 / speed * 100.0) / 100.0)});
  const plant::Model model = scenario::MakeModel(s);
  const driver::Track& track = *s.closed_loop->track;
  const driver::Footprint footprint{s.vehicle.lf_m, s.vehicle.lr_m,
                                    s.closed_loop->vehicle_width_m / 2.0};
  LaneResult result;
  const plant::SimulationResult r = RunScenario(s, model, [&](const plant::StepSample& x) {
    result.worst_m = std::max(
        result.worst_m,
        driver::GateViolation(track, footprint, x.x[plant::kX], x.x[plant::kY], x.x[plant::kPsi]));
    result.max_ay = std::max(result.max_ay, std::abs(x.outputs.ay));
    result.end_x = x.x[plant::kX];
  });
  EXPECT_TRUE(r.ok) << r.error;
  return result;
}

TEST(ClosedLoopDriver, StaysInsideTheIso3888LanesAt60kph) {
  const LaneResult r = Drive(60.0);
  EXPECT_GT(r.end_x, 125.0) << "the run must cover the whole track";
  // Inside every gate, with a margin: the footprint's worst corner stays 0.1 m clear.
  EXPECT_LT(r.worst_m, -0.1) << "worst corner " << r.worst_m << " m (max a_y " << r.max_ay << ")";
}

TEST(ClosedLoopDriver, HighestEntrySpeedIn5kphSteps) {
  double highest = 0.0;
  for (double kph = 60.0; kph <= 80.0; kph += 5.0) {
    const LaneResult r = Drive(kph);
    std::printf("%4.0f km/h: worst corner %+.3f m, max a_y %.2f m/s^2\n", kph, r.worst_m, r.max_ay);
    if (r.worst_m > 0.0) break;
    highest = kph;
  }
  RecordProperty("highest_entry_speed_kph", std::to_string(static_cast<int>(highest)));
  std::printf("highest entry speed inside the lanes: %.0f km/h\n", highest);
  EXPECT_GE(highest, 60.0);
  // docs/model.md 8.4: at 80 km/h the return lane asks for more grip than mu = 0.85 gives.
  EXPECT_LT(highest, 80.0);
}

// Records the state each sample was computed from, around the closed-loop source.
class RecordingSource final : public plant::ExchangeSource {
 public:
  explicit RecordingSource(plant::ExchangeSource& inner) : inner_(inner) {}
  plant::InputSample Sample(long long k, double t_k, const plant::StateVector& state) override {
    seen_x.push_back(state[plant::kX]);
    return inner_.Sample(k, t_k, state);
  }
  std::vector<double> seen_x;  // X of the state sample k was computed from

 private:
  plant::ExchangeSource& inner_;
};

TEST(ClosedLoopDriver, AnswersTheInitialStateTwiceThenOneStepLate) {
  const scenario::Scenario s = scenario::LoadScenario(kScenario, {"duration_s=0.1"});
  const plant::Model model = scenario::MakeModel(s);
  const scenario::ProfileInputs road{scenario::NoSteer{}, scenario::SmoothRoad{}};
  const scenario::ClosedLoopSpec& c = *s.closed_loop;
  ClosedLoopSource source(
      road, FollowerFor(model, c.preview_s, c.bandwidth_rad_per_s, c.damping, c.max_delta_rad),
      c.path);
  RecordingSource recording(source);
  plant::SimulationOptions options;
  const plant::SimulationResult r =
      plant::SimulateSampled(model, recording, s.duration_s, s.exchange_step_s, options);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(recording.seen_x.size(), 101u);  // samples 0..N of N = 100 exchange steps
  // delta_0 and delta_1 from x_0; delta_k from x_k-1 after: X of x_k-1 is V (k-1) h_x.
  EXPECT_EQ(recording.seen_x[0], 0.0);
  EXPECT_EQ(recording.seen_x[1], 0.0);
  for (std::size_t k = 2; k < recording.seen_x.size(); ++k) {
    EXPECT_NEAR(recording.seen_x[k], s.speed_mps * static_cast<double>(k - 1) * s.exchange_step_s,
                1e-9)
        << "sample " << k;
  }
}

}  // namespace
}  // namespace roadrig::sim
