// The distributed runtime's subcommands: `roadrig road|driver|plant|monitor SCENARIO` (one
// process each) and `roadrig launch SCENARIO` (all four, their exit codes and logs collected).

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/data_files.h"
#include "cli/roles.h"
#include "config/config_error.h"
#include "config/folder_lock.h"
#include "config/text_file.h"
#include "driver/core/path_follower.h"
#include "driver/node/driver_process.h"
#include "driver/node/human_sources.h"
#include "monitor/node/monitor_process.h"
#include "plant/node/adapters.h"
#include "plant/node/plant_process.h"
#include "road/node/road_process.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/launch.h"
#include "runtime/log.h"
#include "runtime/security.h"
#include "scenario/scenario.h"
#include "sim/closed_loop.h"
#include "sim/run.h"

namespace roadrig::cli {

namespace {

namespace fs = std::filesystem;

struct NodeArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  node::NodeOptions options;
  std::string out;     // monitor and launch
  std::string expect;  // launch: --expect FILE
  std::string junit;   // launch: --junit FILE
  bool quiet = false;  // monitor and launch: no live view
  int view_fd = 2;     // monitor: where the live view goes
  std::string clock = "lockstep";
  std::string security;             // --security DIR
  std::string identity;             // --identity NAME (default: the role's)
  bool run_id_given = false;        // launch: else it picks one that is free
  driver_node::DriverSetup driver;  // driver
  // driver --input: a person at a wheel or keyboard
  std::string input;
  bool engaged = false;
  bool strength_given = false;
  double wheel_range_deg = 450.0;
  std::string axis_positive = "right";
  driver::AxisCalibration axis;
  bool axis_range_given = false;
  int engage_button = driver::kBtnSouth;
};

void AddNodeOptions(CLI::App* sub, NodeArgs* a) {
  sub->add_option("scenario", a->scenario, "scenario file (YAML)")->required();
  sub->add_option("--set", a->overrides, "override a key of the scenario: KEY=VALUE")->take_all();
  sub->add_option("--domain", a->options.domain_id, "DDS domain id (0-232)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  sub->add_option("--run-id", a->options.run_id,
                  "run id: the DDS partition of the run, held by one plant at a time (launch: "
                  "one that is free when none is given)")
      ->check(RunIdCheck())
      ->each([a](const std::string&) { a->run_id_given = true; })
      ->capture_default_str();
  // Given by roadrig launch to its processes: they belong to its plant only.
  sub->add_option("--session", a->options.session, "")->group("");
  sub->add_option("--prefix", a->options.topic_prefix, "topic name prefix")->capture_default_str();
  sub->add_option("--qos", a->options.qos_file, "QoS profile file (default deploy/qos/local.xml)");
  sub->add_option("--peers", a->options.peers,
                  "unicast discovery across machines: the IPv4 addresses of the rig's hosts, "
                  "ADDR[,ADDR...] (every participant id at each; in place of the QoS file's "
                  "transports and peers)")
      ->delimiter(',')
      ->check(Ipv4Check());
  sub->add_option("--discovery-server", a->options.discovery_servers,
                  "Fast DDS discovery servers for larger labs, IPV4:PORT[,IPV4:PORT...] (the "
                  "i-th is server id i, as `fastdds discovery -i i`); excludes --peers")
      ->delimiter(',');
  sub->add_option("--barrier-timeout-s", a->options.barrier_timeout_s,
                  "how long to wait for the peers at start")
      ->check(FiniteIn(0.0, 86400.0, /*min_open=*/true))
      ->capture_default_str();
  sub->add_option("--peer-timeout-s", a->options.peer_timeout_s,
                  "how long a step may wait for a peer's sample")
      ->check(FiniteIn(0.0, 86400.0, /*min_open=*/true))
      ->capture_default_str();
  sub->add_option("--security", a->security,
                  "DDS Security: the lab's security folder (roadrig security init DIR); only "
                  "processes with its credentials join, each writing its own topics only "
                  "(docs/security.md)");
  sub->add_option("--identity", a->identity,
                  "--security: the identity of this process in DIR (default its role: plant, "
                  "road, driver, monitor; a driver added with roadrig security add-driver NAME)");
  sub->add_option("--clock", a->clock,
                  "lockstep: every step waits for its samples (deterministic, as fast as the "
                  "peers go); realtime: the plant runs each step at its wall-clock deadline and "
                  "holds a sample that is late (scenario key input_policy)")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  sub->add_flag("--normal-scheduler", a->options.normal_scheduler,
                "--clock realtime: the plant and a closed-loop driver keep the normal scheduler "
                "and pageable memory instead of SCHED_FIFO 80 and locked memory "
                "(docs/realtime.md)");
}

// The scenario as every process loads it, checked for a distributed run; `role` (plant, road,
// driver, monitor; "" for launch, whose processes check their own) for --security.
RoleScenario Load(NodeArgs* a, const std::string& role) {
  log::SetRunId(a->options.run_id);
  if (a->options.qos_file.empty()) {
    a->options.qos_file = DefaultQosFile();
  } else {
    // A QoS file that is not there is bad usage (exit 2), named before anything starts.
    config::CheckReadableFile(a->options.qos_file, config::kJsonFileLimit, "a QoS profile file");
  }
  a->options.realtime = a->clock == "realtime";
  if (a->security.empty() && !a->identity.empty()) {
    throw config::ConfigError("--identity", "", "needs --security DIR");
  }
  if (!a->security.empty()) {
    // A folder that cannot work is refused before anything runs (file and reason).
    for (const std::string& r : role.empty()
                                    ? std::vector<std::string>{"plant", "road", "driver", "monitor"}
                                    : std::vector<std::string>{role}) {
      const std::string identity = a->identity.empty() || role.empty() ? r : a->identity;
      const std::string why = security::Check(a->security, identity, r, &a->options.security);
      if (!why.empty()) throw config::ConfigError("--security", "", why);
    }
  }
  return LoadRoleScenario(a->scenario, a->overrides, &a->options);
}

int Plant(NodeArgs* a) {
  const RoleScenario l = Load(a, "plant");
  const PlantSetup p = PlantSetupOf(l);
  return plant_node::RunPlantNode(a->options, p.run);
}

int Road(NodeArgs* a) {
  const RoleScenario l = Load(a, "road");
  return road_node::RunRoadNode(a->options, l.grid, l.hash, RoadProfileOf(l));
}

int Driver(NodeArgs* a) {
  const RoleScenario l = Load(a, "driver");
  const scenario::Scenario& s = l.scenario;
  if (!a->input.empty()) {
    // A person: answers the states with the wheel's angle, stronger than the scripted driver.
    driver::HumanInputParams params;
    params.axis = a->axis;
    // ISO 8855: delta is positive to the left; an axis that grows to the right is inverted.
    params.axis.invert = a->axis_positive == "right";
    params.axis.range_from_device = !a->axis_range_given;
    params.wheel_range_rad = a->wheel_range_deg * std::numbers::pi / 180.0;
    params.steering_ratio = s.vehicle.steering_ratio;
    params.engage_button = a->engage_button;
    if (!a->strength_given) a->driver.strength = 20;
    std::unique_ptr<driver_node::HumanInput> human;
    try {
      human = driver_node::OpenHumanInput(a->input, params, a->engaged);
    } catch (const runtime::Error& e) {  // a bad --input: bad input (exit 2)
      throw config::ConfigError(a->input, "", e.what());
    }
    driver_node::DriverRun run = DriverRunOf(l, a->driver);
    run.law = human.get();
    return driver_node::RunDriverNode(a->options, run);
  }
  return driver_node::RunDriverNode(a->options, DriverRunOf(l, a->driver));
}

int Monitor(NodeArgs* a) {
  const RoleScenario l = Load(a, "monitor");
  const std::string out = a->out.empty() ? "results/" + l.scenario.name : a->out;
  monitor_node::MonitorRun run = MonitorRunOf(l, out);
  const config::FolderLock held = config::FolderLock::Take(out);  // a launch's, handed down
  run.quiet = a->quiet;
  run.view_fd = a->view_fd;
  return monitor_node::RunMonitorNode(a->options, run);
}

// ---- launch ----

int Launch(NodeArgs* a) {
  if (!a->identity.empty()) {
    throw config::ConfigError("--identity", "",
                              "is for one process: launch's are plant, road, driver and monitor");
  }
  std::random_device random;
  if (!a->run_id_given) {
    // A run id of its own: two launches without one do not meet (a run id is one run's).
    char id[16];
    std::snprintf(id, sizeof id, "r%08x", static_cast<unsigned>(random()));
    a->options.run_id = id;
    std::printf("roadrig launch: run id %s (none given)\n", id);
  }
  // This launch's processes belong to its plant only (node::Control::Apply).
  a->options.session = ((static_cast<std::uint64_t>(random()) << 32) | random()) | 1;
  const RoleScenario l = Load(a, "");  // refuse a bad scenario before starting anything
  sim::CheckExpectOptions(l.scenario, a->expect, a->junit);
  const std::string out = a->out.empty() ? "results/" + l.scenario.name : a->out;
  sim::CheckOutputPaths(out, a->junit);
  fs::create_directories(out + "/logs");
  // The folder is this launch's from now on; its monitor takes the lock over.
  config::FolderLock held = config::FolderLock::Take(out);
  config::RemoveEarlierVerdicts(out);
  held.HandToChildren();
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> common = {a->scenario};
  for (const std::string& s : a->overrides) {
    common.push_back("--set");
    common.push_back(s);
  }
  for (const std::string& s :
       {std::string("--domain"), std::to_string(a->options.domain_id), std::string("--run-id"),
        a->options.run_id, std::string("--prefix"), a->options.topic_prefix, std::string("--qos"),
        a->options.qos_file, std::string("--barrier-timeout-s"),
        std::to_string(a->options.barrier_timeout_s), std::string("--peer-timeout-s"),
        std::to_string(a->options.peer_timeout_s), std::string("--clock"), a->clock,
        std::string("--session"), std::to_string(a->options.session)}) {
    common.push_back(s);
  }
  if (a->options.normal_scheduler) common.push_back("--normal-scheduler");
  if (!a->security.empty()) {
    common.push_back("--security");
    common.push_back(a->options.security.dir);
  }
  if (!a->options.peers.empty()) {
    std::string peers;
    for (const std::string& p : a->options.peers) peers += (peers.empty() ? "" : ",") + p;
    common.push_back("--peers");
    common.push_back(peers);
  }
  if (!a->options.discovery_servers.empty()) {
    std::string servers;
    for (const std::string& d : a->options.discovery_servers) {
      servers += (servers.empty() ? "" : ",") + d;
    }
    common.push_back("--discovery-server");
    common.push_back(servers);
  }
  const std::vector<std::string> roles = {"monitor", "plant", "road", "driver"};
  // The children log at the level of this process (the global option, before the subcommand).
  const std::string log_level = log::LevelName(log::GetLevel());
  std::vector<runtime::ChildSpec> children;
  for (const std::string& role : roles) {
    runtime::ChildSpec child{role,
                             {exe, "--log-level", log_level, role},
                             out + "/logs/" + role + ".log",
                             role == "monitor"};
    child.argv.insert(child.argv.end(), common.begin(), common.end());
    if (role == "monitor") {
      child.argv.push_back("--out");
      child.argv.push_back(out);
      if (a->quiet) child.argv.push_back("--quiet");
      child.argv.push_back("--view-fd");
      child.argv.push_back("3");
    }
    children.push_back(std::move(child));
  }
  const std::vector<runtime::ChildExit> exits = runtime::Supervise(children);
  int failed = 0;
  std::vector<int> codes;
  for (const runtime::ChildExit& e : exits) {
    codes.push_back(e.code);
    if (e.code != 0) ++failed;
  }
  for (std::size_t i = 0; i < roles.size(); ++i) {
    std::printf("%-8s exit %d  (log %s/logs/%s.log)\n", roles[i].c_str(), codes[i], out.c_str(),
                roles[i].c_str());
  }
  // The plant refused the run id (another run holds it): bad usage, as the plant says.
  if (codes[1] == kExitUsage) return kExitUsage;
  if (failed != 0) return kExitFailed;
  std::printf("results: %s/trace.csv %s/summary.json (process status: %s/status.json)\n",
              out.c_str(), out.c_str(), out.c_str());
  return JudgeAfterRun(out, !l.scenario.expect.empty(), a->expect, a->junit);
}

}  // namespace

void RegisterNodeCommands(CLI::App& app, CommandRegistry* registry) {
  struct Role {
    const char* name;
    const char* help;
    int (*run)(NodeArgs*);
  };
  const Role roles[] = {
      {"plant", "The plant process: owns the clock, integrates in lockstep", &Plant},
      {"road", "The road process: publishes the road under the wheels per exchange step", &Road},
      {"driver", "The driver process: the steering profile or the closed-loop driver", &Driver},
      {"monitor", "The monitor process: records trace.csv and summary.json", &Monitor},
      {"launch", "Start the four processes of a distributed run and collect them", &Launch},
  };
  for (const Role& role : roles) {
    auto args = std::make_shared<NodeArgs>();
    CLI::App* sub = app.add_subcommand(role.name, role.help);
    AddNodeOptions(sub, args.get());
    if (std::string(role.name) == "monitor" || std::string(role.name) == "launch") {
      sub->add_option("--out", args->out, "output folder (default results/NAME)")
          ->check(NonEmpty());
      sub->add_flag("--quiet", args->quiet, "no live view of the run");
    }
    if (std::string(role.name) == "launch") AddExpectOptions(sub, &args->expect, &args->junit);
    if (std::string(role.name) == "road" || std::string(role.name) == "driver") {
      sub->add_flag("--rejoin", args->options.rejoin,
                    "restarted while the run goes on: take up at the plant's progress");
    }
    if (std::string(role.name) == "driver") {
      sub->add_option_function<std::uint32_t>(
          "--strength",
          [args](std::uint32_t v) {
            args->driver.strength = v;
            args->strength_given = true;
          },
          "ownership strength on the driver topic: the strongest alive driver steers "
          "(default 10, with --input 20)");
      sub->add_option("--input", args->input,
                      "a person steers: evdev:/dev/input/eventN (a wheel or game controller), "
                      "events:FILE (a recording of one, replayed against simulation time) or "
                      "keyboard (arrows or a/d, space centres, e engages, q quits)");
      sub->add_flag("--engaged", args->engaged,
                    "--input: steer from the start (else the engage button or 'e' takes over, "
                    "and hands back when pressed again)");
      sub->add_option("--wheel-range-deg", args->wheel_range_deg,
                      "--input: steering-wheel angle at full deflection of the axis")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub->add_option("--axis-code", args->axis.code, "--input evdev: the ABS_* axis (0 = ABS_X)")
          ->capture_default_str();
      sub->add_option_function<std::vector<int>>(
             "--axis-range",
             [args](const std::vector<int>& v) {
               args->axis.min = v[0];
               args->axis.center = v[1];
               args->axis.max = v[2];
               args->axis_range_given = true;
             },
             "--input: raw MIN CENTRE MAX of the axis (default: the device's own range)")
          ->expected(3);
      sub->add_option("--deadzone", args->axis.deadzone,
                      "--input: raw distance from the centre that still reads straight")
          ->capture_default_str();
      sub->add_option("--axis-positive", args->axis_positive,
                      "--input: the way the raw axis grows (delta is positive to the left)")
          ->check(CLI::IsMember({"left", "right"}))
          ->capture_default_str();
      sub->add_option("--engage-button", args->engage_button,
                      "--input: the BTN_* / KEY_* code whose press takes over and hands back "
                      "(default BTN_SOUTH)")
          ->capture_default_str();
      sub->add_flag("--answer-states", args->driver.answer_states,
                    "open loop: publish command k+1 on state k instead of running ahead, so that "
                    "a stronger driver can take over at any step");
    }
    if (std::string(role.name) == "monitor") {
      sub->add_option("--view-fd", args->view_fd,
                      "file descriptor of the live view (default 2; redrawn in place on a "
                      "terminal, a line a second otherwise)")
          ->check(CLI::NonNegativeNumber);
    }
    registry->Add(sub, [args, run = role.run] { return run(args.get()); });
  }
}

}  // namespace roadrig::cli
