#include "cli/commands.h"

#include <filesystem>

#include "runtime/log.h"

namespace roadrig::cli {

void CommandRegistry::Add(CLI::App* sub, std::function<int()> action) {
  entries_.push_back({sub, std::move(action)});
}

int CommandRegistry::Run() const {
  for (const Entry& e : entries_) {
    if (e.sub->parsed()) return e.action();
  }
  log::Error("no subcommand given (see --help)");
  return kExitUsage;
}

}  // namespace roadrig::cli
