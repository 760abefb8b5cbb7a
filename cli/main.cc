// roadrig: the one binary, with subcommands. Exit codes: 0 done, 1 failed, 2 bad input or usage.

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "config/config_error.h"
#include "runtime/log.h"

int main(int argc, char** argv) {
  CLI::App app{"roadrig: deterministic 9-DOF ride-and-handling vehicle simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROADRIG_VERSION));
  // Global, before or after the subcommand's name (fallthrough: every subcommand added below
  // hands the options it does not know to the app).
  std::string log_level = "info";
  app.add_option("--log-level", log_level,
                 "what the process writes to stderr: trace, debug, info, warn, error or off")
      ->check([](const std::string& text) {
        roadrig::log::Level level;
        return roadrig::log::ParseLevel(text, &level)
                   ? std::string()
                   : "'" + text + "' is not trace, debug, info, warn, error or off";
      })
      ->type_name("LEVEL")
      ->capture_default_str();
  app.fallthrough();
  roadrig::cli::CommandRegistry registry;
  roadrig::cli::RegisterRunCommand(app, &registry);
  roadrig::cli::RegisterReplayCommand(app, &registry);
  roadrig::cli::RegisterSweepCommand(app, &registry);
  roadrig::cli::RegisterNodeCommands(app, &registry);
  roadrig::cli::RegisterCaseCommand(app, &registry);
  roadrig::cli::RegisterPlotCommand(app, &registry);
  roadrig::cli::RegisterReportCommand(app, &registry);
  roadrig::cli::RegisterDoctorCommand(app, &registry);
  roadrig::cli::RegisterSecurityCommand(app, &registry);
  roadrig::cli::RegisterDescribeCommand(app, &registry);
  roadrig::cli::RegisterCheckCommand(app, &registry);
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
  // The log of the process, named after its subcommand (plant, road, driver, monitor, launch,
  // run, sweep, ...); the node subcommands add their run id once they loaded the scenario.
  roadrig::log::Level level = roadrig::log::Level::kInfo;
  roadrig::log::ParseLevel(log_level, &level);
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  roadrig::log::Init(chosen.empty() ? "roadrig" : chosen.front()->get_name(), level);
  int code = roadrig::cli::kExitDone;
  try {
    code = registry.Run();
  } catch (const roadrig::config::ConfigError& e) {
    roadrig::log::Error("{}", e.what());
    code = roadrig::cli::kExitUsage;
  } catch (const std::exception& e) {
    roadrig::log::Error("failed: {}", e.what());
    code = roadrig::cli::kExitFailed;
  }
  roadrig::log::Flush();
  return code;
}
