// roadrig: the one binary, with subcommands. Exit codes: 0 done, 1 failed, 2 bad input or usage.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "plant/config/config_error.h"

int main(int argc, char** argv) {
  CLI::App app{"roadrig: deterministic 9-DOF ride-and-handling vehicle simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROADRIG_VERSION));
  roadrig::cli::CommandRegistry registry;
  roadrig::cli::RegisterRunCommand(app, &registry);
  roadrig::cli::RegisterReplayCommand(app, &registry);
  roadrig::cli::RegisterSweepCommand(app, &registry);
  roadrig::cli::RegisterNodeCommands(app, &registry);
  roadrig::cli::RegisterCaseCommand(app, &registry);
  roadrig::cli::RegisterPlotCommand(app, &registry);
  roadrig::cli::RegisterReportCommand(app, &registry);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return roadrig::cli::kExitUsage;
  }
  try {
    return registry.Run();
  } catch (const roadrig::config::ConfigError& e) {
    std::fprintf(stderr, "roadrig: error: %s\n", e.what());
    return roadrig::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roadrig: failed: %s\n", e.what());
    return roadrig::cli::kExitFailed;
  }
}
