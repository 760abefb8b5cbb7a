#pragma once
// `roadrig check DIR`: a recording judged against the expectations of its scenario (the
// "expect" of DIR/summary.json) or of a file (docs/ci.md). Reads DIR's files; the judgement
// itself is scenario::Judge.

#include <string>
#include <vector>

#include "scenario/expect.h"
#include "scenario/scenario.h"

namespace roadrig::sim {

struct CheckResult {
  std::string suite;  ///< "roadrig.NAME", NAME the scenario's
  std::vector<scenario::Outcome> outcomes;
  bool passed() const {
    for (const scenario::Outcome& o : outcomes) {
      if (!o.passed) return false;
    }
    return true;
  }
};

/// Judges the recording in `dir` (summary.json, and trace.csv where an expectation needs it)
/// against the expectations of `expect_file` (a YAML mapping of expectations, or a scenario
/// with an `expect` block) or, when it is empty, those recorded in summary.json. Throws
/// config::ConfigError naming the file and key: no summary.json or a broken one, a broken
/// expect file, no expectation at all, a trace.csv that cannot be read.
CheckResult CheckRecording(const std::string& dir, const std::string& expect_file);

/// Before a run into `out` (`roadrig run`, `roadrig launch`) or a check of it (`roadrig check`):
/// `out` a folder (or not there yet), and a `junit` file (when asked for) that is none of the
/// run's own files (trace, inputs, summary, status, failure, logs) and can be written. Throws
/// config::ConfigError naming the option.
void CheckOutputPaths(const std::string& out, const std::string& junit);

/// Before a run (`roadrig run`, `roadrig launch`) of `scenario`: `expect_file` readable and
/// valid, and something to judge when `junit` is asked for. Throws config::ConfigError.
void CheckExpectOptions(const scenario::Scenario& scenario, const std::string& expect_file,
                        const std::string& junit);

}  // namespace roadrig::sim
