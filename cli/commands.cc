#include "cli/commands.h"

#include <cstdio>
#include <filesystem>

namespace roadrig::cli {

void CommandRegistry::Add(CLI::App* sub, std::function<int()> action) {
  entries_.push_back({sub, std::move(action)});
}

int CommandRegistry::Run() const {
  for (const Entry& e : entries_) {
    if (e.sub->parsed()) return e.action();
  }
  std::fprintf(stderr, "roadrig: no subcommand given (see --help)\n");
  return kExitUsage;
}

std::string DefaultVehicleFile() {
  const std::string relative = "scenarios/vehicles/paper_table1.yaml";
  if (std::filesystem::exists(relative)) return relative;
  return std::string(ROADRIG_SOURCE_DIR) + "/" + relative;
}

}  // namespace roadrig::cli
