#pragma once
// Replay of a recording (`roadrig replay DIR`): the resolved scenario of DIR/summary.json and the
// exchange samples of DIR/inputs.csv fed back into the plant in one process, every trace row and
// every metric compared with the recording's, as text (%.17g round-trips, so equal text is equal
// bits). The same scenario and the same samples must give the same bits.

#include <string>
#include <vector>

#include "monitor/core/inputs_format.h"
#include "plant/integrator/simulate.h"

namespace roadrig::sim {

/// Feeds recorded exchange samples to the plant, sample k for step k.
class RecordedSource final : public plant::ExchangeSource {
 public:
  explicit RecordedSource(const std::vector<monitor::InputsRow>& rows) : rows_(rows) {}
  plant::InputSample Sample(long long k, double t_k, const plant::StateVector& latest) override;

 private:
  const std::vector<monitor::InputsRow>& rows_;
};

struct ReplayResult {
  bool identical = false;
  /// The first difference: "step K (t = T s), column NAME: recorded A, replayed B", or of the
  /// metrics, or of the number of rows.
  std::string difference;
  long long rows_compared = 0;
  long long steps = 0;  ///< exchange steps replayed
};

/// Replays DIR. Throws config::ConfigError naming the file and key or line for a recording that
/// cannot be replayed (missing or broken summary.json, inputs.csv or trace.csv, a scenario whose
/// parameter hash is not the recorded one, samples missing or out of order, analytic inputs).
ReplayResult Replay(const std::string& dir);

}  // namespace roadrig::sim
