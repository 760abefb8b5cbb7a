// `roadrig replay DIR`: feeds a recording's inputs.csv back into the plant in one process and
// checks that every output is identical, bit for bit. Exit 0 identical, 1 not (naming the first
// differing step and column), 2 a recording that cannot be replayed (naming file and key).

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "runtime/log.h"
#include "sim/replay.h"

namespace roadrig::cli {

void RegisterReplayCommand(CLI::App& app, CommandRegistry* registry) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Feed a recording's inputs.csv back into the plant and compare every output");
  sub->add_option("dir", *dir, "a run's folder: summary.json, inputs.csv, trace.csv")->required();
  registry->Add(sub, [dir] {
    // Bad input (config::ConfigError) is turned into exit 2 by main.
    const sim::ReplayResult r = sim::Replay(*dir);
    if (!r.identical) {
      log::Error("{}: differs at {}", *dir, r.difference);
      return kExitFailed;
    }
    std::printf(
        "roadrig replay: %s: identical, %lld exchange steps, %lld trace rows and every "
        "metric, bit for bit\n",
        dir->c_str(), r.steps, r.rows_compared);
    return kExitDone;
  });
}

}  // namespace roadrig::cli
