// The four roles in one process over the in-memory bus, on the simulated clock
// (runtime/memory_bus.h): the same role code the processes run (cli/roles.h), so that the
// protocol's cases (barrier, lockstep, real-time pacing, the input policy, late and bad samples,
// a peer that dies, another scenario) are deterministic tests that no load can starve. The
// simulated clock only moves when every role waits, so every time asserted here is exact.

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/roles.h"
#include "runtime/control.h"
#include "runtime/log.h"
#include "runtime/memory_bus.h"

namespace roadrig::runtime {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string Source(const std::string& relative) {
  return std::string(ROADRIG_SOURCE_DIR) + "/" + relative;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(Slurp(path)); }

// A fresh folder under the test's working directory.
std::string Dir(const std::string& name) {
  const std::string dir = (fs::current_path() / "memory_run" / name).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `roadrig run SCENARIO --out DIR`: the in-process face of the plant.
std::string RunInProcess(const std::string& scenario, const std::string& name) {
  const std::string dir = Dir(name + "_run");
  const std::string command =
      std::string(ROADRIG_BIN) + " run " + scenario + " --quiet --out " + dir + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return dir;
}

// What a test changes in the four roles.
struct Faults {
  std::function<road::WheelRoad(double t, const road::WheelRoad& w)> road;  // a faulty road
  double stall_road_at_s = -1.0;          // the road stalls before its sample of this time ...
  std::chrono::nanoseconds stall_for{0};  // ... for this long (simulated)
  bool no_driver = false;
  std::string driver_run_id;            // a driver started with another --run-id
  std::vector<std::string> overrides;   // --set KEY=VALUE of every role
  std::string road_hash;                // a road of another scenario
  double joiner_barrier_timeout_s = 0;  // > 0: road's, driver's and monitor's barrier timeout
  bool secured = false;  // DDS Security: every process authenticates its peers (SimSettings)
  std::string severed;   // "road" or "monitor": it and the plant never hear each other (a
                         // stalled handshake, SimWorld::Sever); it may join again, as a process
  bool severed_for_good = false;  // ... not even once it joined again
};

struct MemoryRun {
  std::map<std::string, int> codes;
  std::string dir;
  double sim_seconds = 0.0;  // simulated time the run took
};

// The four roles of `scenario` on one simulated bus; `during` runs as one more actor (it may
// watch the states and kill or stop a role).
MemoryRun RunInMemory(const std::string& scenario, const std::string& name, bool realtime,
                      const Faults& faults = {},
                      const std::function<void(SimWorld*, Joined*)>& during = {},
                      const driver_node::DriverSetup& driver_setup = {},
                      const std::string& during_as = "watcher") {
  MemoryRun result;
  result.dir = Dir(name + "_memory");
  node::NodeOptions options;
  options.run_id = "mem";
  options.realtime = realtime;
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, faults.overrides, &options);
  node::NodeOptions joiner = options;
  if (faults.joiner_barrier_timeout_s > 0)
    joiner.barrier_timeout_s = faults.joiner_barrier_timeout_s;
  const cli::PlantSetup plant = cli::PlantSetupOf(l);
  road_node::RoadProfile road = cli::RoadProfileOf(l);
  if (faults.road) road = [road, f = faults.road](double t) { return f(t, road(t)); };
  const driver_node::DriverRun driver = cli::DriverRunOf(l, driver_setup);
  monitor_node::MonitorRun monitor = cli::MonitorRunOf(l, result.dir);
  monitor.quiet = true;

  SimSettings settings;
  settings.secured = faults.secured;
  SimWorld world(settings);
  if (faults.stall_road_at_s >= 0.0) {
    road = [road, &world, &faults](double t) {
      if (t == faults.stall_road_at_s) world.SleepUntil(world.Now() + faults.stall_for);
      return road(t);
    };
  }
  const TimePoint start = world.Now();
  auto plant_bus = world.Join("plant", "mem", realtime);
  auto road_bus = world.Join("road", "mem", realtime);
  node::NodeOptions driver_options = joiner;
  if (!faults.driver_run_id.empty()) driver_options.run_id = faults.driver_run_id;
  auto driver_bus =
      faults.no_driver ? nullptr : world.Join("driver", driver_options.run_id, realtime);
  auto monitor_bus = world.Join("monitor", "mem", realtime);
  // `during`'s own bus, joined with the others: discovered before any role begins.
  auto watcher_bus = during ? world.Join(during_as, "mem", realtime) : nullptr;
  if (!faults.severed.empty()) world.Sever("plant", faults.severed, faults.severed_for_good);
  // A joiner that joins again as a process does: its first bus, then a new one each time.
  const auto rejoining = [&](std::unique_ptr<Joined>* first, const std::string& process) {
    return [first, process, &world, realtime]() -> std::unique_ptr<Joined> {
      if (*first) return std::move(*first);
      return world.Join(process, "mem", realtime);
    };
  };
  world.Hold();  // until every role is spawned: the first may not run the clock on alone
  world.Spawn("monitor", [&] {
    return faults.severed == "monitor"
               ? monitor_node::RunMonitor(rejoining(&monitor_bus, "monitor"), joiner, monitor)
               : monitor_node::RunMonitor(monitor_bus.get(), joiner, monitor);
  });
  world.Spawn("plant", [&] { return plant_node::RunPlant(plant_bus.get(), options, plant.run); });
  world.Spawn("road", [&] {
    const std::string& hash = faults.road_hash.empty() ? l.hash : faults.road_hash;
    return faults.severed == "road"
               ? road_node::RunRoad(rejoining(&road_bus, "road"), joiner, l.grid, hash, road)
               : road_node::RunRoad(road_bus.get(), joiner, l.grid, hash, road);
  });
  if (!faults.no_driver) {
    world.Spawn("driver",
                [&] { return driver_node::RunDriver(driver_bus.get(), driver_options, driver); });
  }
  if (during) {
    world.Spawn("watcher", [&] {
      during(&world, watcher_bus.get());
      return 0;
    });
  }
  world.Release();
  result.codes = world.JoinAll();
  result.sim_seconds = std::chrono::duration<double>(world.Now() - start).count();
  return result;
}

// Blocks (an actor) until the state of `step` is published.
void AwaitState(Joined* bus, std::uint64_t step) {
  Reader<msg::VehicleState> states(bus);
  msg::VehicleState s;
  for (;;) {
    if (states.Take(&s, 1s) && s.header().step() >= step) return;
  }
}

void ExpectSameRecording(const std::string& run_dir, const std::string& memory_dir) {
  EXPECT_EQ(Slurp(run_dir + "/trace.csv"), Slurp(memory_dir + "/trace.csv"));
  EXPECT_EQ(Slurp(run_dir + "/inputs.csv"), Slurp(memory_dir + "/inputs.csv"));
  nlohmann::json a = Json(run_dir + "/summary.json");
  nlohmann::json b = Json(memory_dir + "/summary.json");
  EXPECT_TRUE(b["recording"]["complete"].get<bool>());
  EXPECT_TRUE(b["recording"]["input_topics_complete"].get<bool>());
  for (nlohmann::json* j : {&a, &b}) {
    j->erase("recording");
    j->erase("plant");
  }
  EXPECT_EQ(a, b);
}

TEST(MemoryRun, StepSteerInLockstepEqualsTheInProcessRunAndTakesNoSimulatedTime) {
  const std::string scenario = Source("scenarios/paper/step.yaml");
  const MemoryRun m = RunInMemory(scenario, "step", false);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role;
  ExpectSameRecording(RunInProcess(scenario, "step"), m.dir);
  // Nothing waited for a timeout: in lockstep a healthy run takes no simulated time.
  EXPECT_LT(m.sim_seconds, 0.1);
}

TEST(MemoryRun, ASecondPlantOnTheRunIdIsRefusedAndTheRunGoesOnUntouched) {
  // A run id is one run's: a second plant started while the run goes on (here once the first
  // published the state of step 1000) refuses itself, exit 2, naming the plant that holds it.
  // Past its barrier, it would break the first run ("no driver sample ...").
  const std::string scenario = Source("scenarios/paper/step.yaml");
  node::NodeOptions options;
  options.run_id = "mem";
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, {}, &options);
  const cli::PlantSetup second = cli::PlantSetupOf(l);
  int code = -1;
  std::ostringstream lines;
  log::Init("test", log::Level::kInfo, std::make_shared<spdlog::sinks::ostream_sink_mt>(lines));
  const MemoryRun m =
      RunInMemory(scenario, "second_plant", false, {}, [&](SimWorld* world, Joined* bus) {
        AwaitState(bus, 1000);
        auto own = world->Join("plant2", "mem");
        code = plant_node::RunPlant(own.get(), options, second.run);
      });
  log::Flush();
  log::Init("roadrig", log::Level::kInfo);
  for (const auto& [role, c] : m.codes) EXPECT_EQ(c, 0) << role;
  EXPECT_EQ(code, 2);
  EXPECT_NE(lines.str().find("run id mem is in use on domain 0 by the plant on "),
            std::string::npos)
      << lines.str();
  ExpectSameRecording(RunInProcess(scenario, "second_plant"), m.dir);
}

TEST(MemoryRun, ClosedLoopLaneChangeEqualsTheInProcessRun) {
  const std::string scenario = Source("scenarios/dlc_closed_loop_60kph.yaml");
  const MemoryRun m = RunInMemory(scenario, "closed_loop", false);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role;
  ExpectSameRecording(RunInProcess(scenario, "closed_loop"), m.dir);
}

// 3.2 s at 1 ms: the last step, 3200, is a progress step (every 64). The driver, done once it
// answered state 3199, has left when the plant publishes state 3200; a plant that counted its
// state readers there would take that for a lost monitor and fail the run (in real time too,
// with progress every 8 steps: a run of 3 s).
TEST(MemoryRun, AClosedLoopWhoseLastStepIsAProgressStepEnds) {
  const std::string scenario = Source("scenarios/dlc_closed_loop_60kph.yaml");
  Faults faults;
  faults.overrides = {"duration_s=3.2"};
  const MemoryRun m = RunInMemory(scenario, "closed_loop_3200", false, faults);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role;
  const nlohmann::json s = Json(m.dir + "/summary.json");
  EXPECT_TRUE(s["recording"]["complete"].get<bool>());
  EXPECT_EQ(s["plant"]["events"], nlohmann::json::array());
}

TEST(MemoryRun, RealTimeRunsOnItsDeadlinesAndEqualsTheInProcessRun) {
  const std::string scenario = Source("scenarios/paper/pit.yaml");
  const MemoryRun m = RunInMemory(scenario, "pit_rt", true);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role;
  ExpectSameRecording(RunInProcess(scenario, "pit_rt"), m.dir);
  const nlohmann::json plant = Json(m.dir + "/summary.json")["plant"];
  EXPECT_EQ(plant["clock"], "realtime");
  EXPECT_EQ(plant["deadline_misses"], 0);
  EXPECT_EQ(plant["inputs"]["road"]["late"], 0);
  // 5 s of simulated time paced at its deadlines, after the start delay of 0.5 s.
  EXPECT_GE(m.sim_seconds, 5.5);
  EXPECT_LT(m.sim_seconds, 7.0);
}

// The run's log lines while `body` runs.
std::string LogOf(const std::function<void()>& body) {
  std::ostringstream lines;
  log::Init("test", log::Level::kInfo, std::make_shared<spdlog::sinks::ostream_sink_mt>(lines));
  body();
  log::Flush();
  log::Init("roadrig", log::Level::kInfo);
  return lines.str();
}

TEST(MemoryRun, AMissingDriverEndsTheBarrierAtItsTimeoutNamingIt) {
  Faults f;
  f.no_driver = true;
  // The joiners give up a second before the plant: with equal timeouts, which of them is first
  // (the plant's abort, or the road's own timeout with its diagnosis) is a race.
  f.joiner_barrier_timeout_s = 29.0;
  MemoryRun m;
  const std::string log =
      LogOf([&] { m = RunInMemory(Source("scenarios/paper/step.yaml"), "no_driver", false, f); });
  EXPECT_EQ(m.codes.at("plant"), 1);
  EXPECT_EQ(m.codes.at("road"), 1);
  EXPECT_EQ(m.codes.at("monitor"), 1);
  // The barrier's 30 s, to the simulated millisecond, whatever the machine does meanwhile.
  EXPECT_GE(m.sim_seconds, 30.0);
  EXPECT_LT(m.sim_seconds, 31.0);
  // What the plant heard, and what it did not.
  EXPECT_NE(log.find("failed: start-up barrier: timed out waiting for driver. Discovered: road of "
                     "run mem, monitor of run mem. "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("road of run mem"), std::string::npos) << log;
  EXPECT_NE(log.find("No driver was discovered: not started, or its host is not among the peers."),
            std::string::npos)
      << log;
  // The road heard the plant's ready, not its start.
  EXPECT_NE(log.find("timed out waiting for plant. The plant is ready but did not start the run: "
                     "it waits for another process (its log names which)."),
            std::string::npos)
      << log;
}

TEST(MemoryRun, ADriverOfAnotherRunIdIsNamedAtTheBarrierTimeout) {
  Faults f;
  f.driver_run_id = "men";  // mistyped
  MemoryRun m;
  const std::string log = LogOf(
      [&] { m = RunInMemory(Source("scenarios/paper/step.yaml"), "driver_run_id", false, f); });
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 1) << role;
  EXPECT_NE(log.find("timed out waiting for driver. Discovered: "), std::string::npos) << log;
  EXPECT_NE(log.find("A driver of run men was discovered: started with another --run-id (this "
                     "one is mem)?"),
            std::string::npos)
      << log;
  // The driver, for its part, heard no plant of its run.
  EXPECT_NE(log.find("timed out waiting for plant. Discovered: "), std::string::npos) << log;
  EXPECT_NE(log.find("A plant of run mem was discovered: started with another --run-id (this "
                     "one is men)?"),
            std::string::npos)
      << log;
}

TEST(MemoryRun, AProcessAloneIsToldWhatToCheck) {
  SimWorld world;
  auto bus = world.Join("driver", "mem");
  node::NodeOptions options;
  options.run_id = "mem";
  options.barrier_timeout_s = 2.0;
  const std::string scenario = Source("scenarios/paper/step.yaml");
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, {}, &options);
  const driver_node::DriverRun driver = cli::DriverRunOf(l, {});
  const std::string log = LogOf([&] {
    world.Spawn("driver", [&] { return driver_node::RunDriver(bus.get(), options, driver); });
    world.JoinAll();
  });
  EXPECT_NE(log.find("timed out waiting for plant. No other roadrig process was discovered on "
                     "this domain: check that every process has the same --domain, that --peers"),
            std::string::npos)
      << log;
}

TEST(MemoryRun, ARoadOfAnotherScenarioIsRefusedAtTheBarrier) {
  Faults f;
  f.road_hash = std::string(64, 'a');
  const MemoryRun m = RunInMemory(Source("scenarios/paper/step.yaml"), "other_hash", false, f);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 1) << role;
  EXPECT_FALSE(fs::exists(m.dir + "/trace.csv"));
}

TEST(MemoryRun, ANaNFromTheRoadIsRefusedHeldAndCounted) {
  const std::string scenario = Source("scenarios/paper/step.yaml");
  Faults f;
  f.road = [](double t, road::WheelRoad w) {
    if (t == 2.5) w.u_m[0] = std::numeric_limits<double>::quiet_NaN();
    return w;
  };
  const MemoryRun m = RunInMemory(scenario, "nan_road", false, f);
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role;
  const nlohmann::json road = Json(m.dir + "/summary.json")["plant"]["inputs"]["road"];
  EXPECT_EQ(road["refused"]["nan"], 1);
  EXPECT_EQ(road["held"], 1);
  EXPECT_EQ(road["first_held_step"], 2500);
  // The smooth road is zero: the held sample equals the refused one's, so the trace does not
  // change; what changes is the record.
  EXPECT_EQ(Slurp(RunInProcess(scenario, "nan_road") + "/trace.csv"), Slurp(m.dir + "/trace.csv"));
}

TEST(MemoryRun, ALateRoadInRealTimeIsHeldAndTheCountIsTheSameEveryTime) {
  // The road stalls 400.5 ms (simulated) before its sample of t = 1 s, longer than its window
  // of 256 steps ahead: at 1 kHz the plant holds the road until the samples come again. Half a
  // step more than 400, so that the road's return never ties with one of the plant's deadlines
  // (actors that wake at the same simulated instant run in any order).
  Faults f;
  f.stall_road_at_s = 1.0;
  f.stall_for = 400500us;
  const std::string scenario = Source("scenarios/paper/pit.yaml");
  const MemoryRun a = RunInMemory(scenario, "late_road_a", true, f);
  const MemoryRun b = RunInMemory(scenario, "late_road_b", true, f);
  for (const auto& [role, code] : a.codes) EXPECT_EQ(code, 0) << role;
  const nlohmann::json ra = Json(a.dir + "/summary.json")["plant"]["inputs"]["road"];
  const nlohmann::json rb = Json(b.dir + "/summary.json")["plant"]["inputs"]["road"];
  // The road may publish step 1000 once the plant's progress reaches 1000 - 256 = 744 (its
  // window), heard at the deadline of step 744, and returns 400.5 ms later, between the
  // deadlines of steps 1144 and 1145: the plant holds steps 1000 to 1144.
  EXPECT_EQ(ra["held"], 145);
  EXPECT_EQ(ra["late"], 145);
  EXPECT_EQ(ra["max_hold_steps"], 145);
  EXPECT_EQ(ra["first_held_step"], 1000);
  // Deterministic: the same holds, the same late arrivals, the same trace, every time.
  EXPECT_EQ(ra, rb);
  EXPECT_EQ(Slurp(a.dir + "/trace.csv"), Slurp(b.dir + "/trace.csv"));
  EXPECT_EQ(Slurp(a.dir + "/inputs.csv"), Slurp(b.dir + "/inputs.csv"));
  // The recording shows what the plant integrated: it differs from the in-process run.
  EXPECT_NE(Slurp(RunInProcess(scenario, "late_road") + "/inputs.csv"),
            Slurp(a.dir + "/inputs.csv"));
}

// A run of `scenario` in which `role` is killed once the plant published the state of step 2000.
MemoryRun KilledAfterStep2000(const std::string& scenario, const std::string& name,
                              const std::string& role) {
  return RunInMemory(scenario, name, false, {}, [&](SimWorld* world, Joined* bus) {
    AwaitState(bus, 2000);
    world->Kill(role);
  });
}

// The trace of `m` is a proper prefix of the in-process one.
void ExpectTracePrefix(const MemoryRun& m, const std::string& scenario, const std::string& name) {
  const std::string trace = Slurp(m.dir + "/trace.csv");
  const std::string full = Slurp(RunInProcess(scenario, name) + "/trace.csv");
  ASSERT_FALSE(trace.empty());
  EXPECT_LT(trace.size(), full.size());
  EXPECT_EQ(full.compare(0, trace.size(), trace), 0) << "not a prefix of the full trace";
}

TEST(MemoryRun, AKilledRoadEndsTheRunAndTheRecordingIsAPrefix) {
  const std::string scenario = Source("scenarios/paper/random_C.yaml");
  const MemoryRun m = KilledAfterStep2000(scenario, "road_killed", "road");
  EXPECT_EQ(m.codes.at("road"), 137);
  EXPECT_EQ(m.codes.at("plant"), 1);
  EXPECT_EQ(m.codes.at("driver"), 1);
  EXPECT_EQ(m.codes.at("monitor"), 1);
  ExpectTracePrefix(m, scenario, "road_killed");
  EXPECT_TRUE(fs::exists(m.dir + "/failure.json"));
  EXPECT_NE(Json(m.dir + "/failure.json")["error"].get<std::string>().find("plant"),
            std::string::npos);
}

TEST(MemoryRun, AKilledRequiredMonitorFailsEveryRole) {
  // The run's monitor is required (the default): once it is gone, no process says done, and the
  // plant names the lost reader. Else plant, road and driver would run to the end and exit 0
  // with part of the recording.
  const std::string scenario = Source("scenarios/paper/step.yaml");
  std::ostringstream lines;
  log::Init("test", log::Level::kInfo, std::make_shared<spdlog::sinks::ostream_sink_mt>(lines));
  const MemoryRun m = KilledAfterStep2000(scenario, "monitor_killed", "monitor");
  log::Flush();
  log::Init("roadrig", log::Level::kInfo);
  EXPECT_EQ(m.codes.at("monitor"), 137);
  EXPECT_EQ(m.codes.at("plant"), 1);
  EXPECT_EQ(m.codes.at("road"), 1);
  EXPECT_EQ(m.codes.at("driver"), 1);
  // The plant's own check, not a write that blocked (the simulated monitor's reader is
  // unmatched at its lease, and its history would have taken the rest of the run), and during
  // the run, with the progress, not only at its end (step 6000).
  const std::string said = "failed: a reader of the state topic vanished by step ";
  const std::size_t at = lines.str().find(said);
  ASSERT_NE(at, std::string::npos) << lines.str();
  EXPECT_LT(std::stoll(lines.str().substr(at + said.size())), 6000);
  ExpectTracePrefix(m, scenario, "monitor_killed");
}

// The first step of inputs.csv (step,t,u1..u4,ud1..ud4,delta) whose delta is `delta`; -1: none.
long long FirstStepWithDelta(const std::string& inputs_csv, double delta) {
  std::istringstream in(Slurp(inputs_csv));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (std::stod(line.substr(line.rfind(',') + 1)) == delta) {
      return std::stoll(line.substr(0, line.find(',')));
    }
  }
  return -1;
}

// The delta of inputs.csv's last row.
double LastDelta(const std::string& inputs_csv) {
  const std::string text = Slurp(inputs_csv);
  const std::size_t end = text.find_last_not_of('\n');
  const std::string last = text.substr(text.rfind('\n', end) + 1, end - text.rfind('\n', end));
  return std::stod(last.substr(last.rfind(',') + 1));
}

// The record is by the process whose command was integrated
// (TwoDriversTheRecordIsWhatWasIntegrated), not by strength: by strength it could show a third
// owner change at the end of the run (back to strength 10 at step 5998, when the joiner's writer
// goes while the scripted driver's re-sent last command is on the topic).
TEST(MemoryRun, AStrongerDriverThatJoinsLateTakesOverWithoutStallingTheRun) {
  // The scripted driver (strength 10) answers the states, so that it can be taken over; a
  // second driver of strength 20 joins once the plant has published the state of step 1000
  // (--rejoin: it answers from the first state it hears) and holds 0.02 rad to the end. A
  // joiner that owned the topic before it had heard a state would silence the driver that
  // steers, and the lockstep plant would wait for a command that never comes.
  const std::string scenario = Source("scenarios/paper/step.yaml");
  node::NodeOptions options;
  options.run_id = "mem";
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, {}, &options);
  const auto second = [&](SimWorld* world, Joined* bus) {
    AwaitState(bus, 1000);
    driver_node::DriverRun run = cli::DriverRunOf(l, {20, true});
    run.law = driver_node::ClosedLoop([](const std::array<double, 19>&) { return 0.02; });
    node::NodeOptions late = options;
    late.rejoin = true;
    auto own = world->Join("driver2", "mem");
    EXPECT_EQ(driver_node::RunDriver(own.get(), late, run), 0);
  };
  driver_node::DriverSetup scripted;
  scripted.answer_states = true;
  // When the joiner's first answer lands depends on the threads (no simulated time passes in
  // lockstep): the same outcome is asserted over several runs.
  for (int i = 0; i < 5; ++i) {
    const MemoryRun m =
        RunInMemory(scenario, "takeover" + std::to_string(i), false, {}, second, scripted);
    for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role << " run " << i;
    const nlohmann::json owners = Json(m.dir + "/summary.json")["recording"]["driver_owners"];
    ASSERT_EQ(owners.size(), 2u) << owners;
    EXPECT_EQ(owners[0]["strength"], 10);
    EXPECT_EQ(owners[1]["strength"], 20);
    // The plant integrated the stronger driver's command from its take-over to the end, and the
    // record (the plant's) names the step of the first such command.
    const long long first = FirstStepWithDelta(m.dir + "/inputs.csv", 0.02);
    EXPECT_GT(first, 1000);
    EXPECT_EQ(first, owners[1]["from_step"].get<long long>());
    EXPECT_EQ(owners[0]["to_step"].get<long long>(), first - 1);
    EXPECT_EQ(owners[1]["to_step"], 6000);
    // Who: two processes, both roadrig drivers that said they steer the scenario's way.
    EXPECT_EQ(owners[0]["driver"]["name"], "roadrig driver");
    EXPECT_EQ(owners[1]["driver"]["name"], "roadrig driver");
    EXPECT_EQ(Json(m.dir + "/summary.json")["recording"]["steering_source"], "scenario");
    EXPECT_EQ(LastDelta(m.dir + "/inputs.csv"), 0.02);
  }
}

// The stretches of inputs.csv by who steered: a new one wherever the delta changes from the
// scripted driver's (`scripted`, the same run in process) to 0.02 (the second driver's) or
// back: (first step, true when the second driver's).
std::vector<std::pair<long long, bool>> StretchesOf(const std::string& inputs_csv,
                                                    const std::string& scripted_csv) {
  std::istringstream in(Slurp(inputs_csv)), ref(Slurp(scripted_csv));
  std::string line, other;
  std::getline(in, line);
  std::getline(ref, other);
  std::vector<std::pair<long long, bool>> out;
  while (std::getline(in, line) && std::getline(ref, other)) {
    const double d = std::stod(line.substr(line.rfind(',') + 1));
    const double r = std::stod(other.substr(other.rfind(',') + 1));
    const bool second = d == 0.02 && r != 0.02;
    if (out.empty() || out.back().second != second) {
      out.emplace_back(std::stoll(line.substr(0, line.find(','))), second);
    }
  }
  return out;
}

// Two drivers: a second driver that starts with the others (heard at the barrier) or joins once
// the run is under way, stronger or weaker than the scripted one. In each case the plant's record
// of who steered is what inputs.csv shows, the weaker never steers while the stronger is there,
// and no command of either is counted as refused.
TEST(MemoryRun, TwoDriversTheRecordIsWhatWasIntegrated) {
  const std::string scenario = Source("scenarios/paper/step.yaml");
  node::NodeOptions options;
  options.run_id = "mem";
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, {}, &options);
  const std::string scripted_dir = Dir("two_drivers_scripted");
  {
    // The scripted driver alone, for the deltas it gives.
    const MemoryRun alone = RunInMemory(scenario, "two_drivers_alone", false);
    for (const auto& [role, code] : alone.codes) ASSERT_EQ(code, 0) << role;
    std::filesystem::copy_file(alone.dir + "/inputs.csv", scripted_dir + "_inputs.csv",
                               std::filesystem::copy_options::overwrite_existing);
  }
  struct Case {
    const char* name;
    bool late;
    std::uint32_t strength;
    bool rejoin;  // --rejoin (a late one without it answers 0 and 1 first, then takes up)
    // Discovered with the others, but its role begins this much later (its ready after the
    // others'): the plant waits for every driver it discovered, so it is admitted all the same.
    std::chrono::milliseconds slow{0};
  };
  for (const Case c :
       {Case{"before_stronger", false, 20, false}, Case{"before_weaker", false, 5, false},
        Case{"late_stronger", true, 20, true}, Case{"late_weaker", true, 5, true},
        Case{"late_stronger_without_rejoin", true, 20, false},
        Case{"discovered_stronger_ready_later", false, 20, false, 1500ms}}) {
    const auto second = [&](SimWorld* world, Joined* bus) {
      if (c.late) AwaitState(bus, 1000);
      driver_node::DriverRun run = cli::DriverRunOf(l, {c.strength, true});
      run.law = driver_node::ClosedLoop([](const std::array<double, 19>&) { return 0.02; });
      node::NodeOptions o = options;
      o.rejoin = c.rejoin;
      if (c.slow.count() > 0) {
        // Its bus (named as a driver) joined with the others': discovered by the plant from the
        // start, whatever the threads do; its role begins c.slow later in simulated time.
        bus->clock().SleepUntil(bus->clock().Now() + c.slow);
        EXPECT_EQ(driver_node::RunDriver(bus, o, run), 0) << c.name;
        return;
      }
      auto own = world->Join("driver", "mem");  // a driver of the run, as discovery names it
      EXPECT_EQ(driver_node::RunDriver(own.get(), o, run), 0) << c.name;
    };
    driver_node::DriverSetup scripted;
    scripted.answer_states = true;
    const MemoryRun m = RunInMemory(scenario, std::string("two_drivers_") + c.name, false, {},
                                    second, scripted, c.slow.count() > 0 ? "driver" : "watcher");
    for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 0) << role << " " << c.name;
    const nlohmann::json summary = Json(m.dir + "/summary.json");
    const nlohmann::json owners = summary["recording"]["driver_owners"];
    const auto shown = StretchesOf(m.dir + "/inputs.csv", scripted_dir + "_inputs.csv");
    std::vector<std::pair<long long, bool>> recorded;
    for (const auto& o : owners) {
      recorded.emplace_back(o["from_step"].get<long long>(), o["strength"] == c.strength);
    }
    EXPECT_EQ(recorded, shown) << c.name << ": " << owners;
    if (c.slow.count() > 0) {
      // Admitted at the barrier: the stronger steers from step 0 to the end, no hand-over.
      const std::vector<std::pair<long long, bool>> throughout{{0, true}};
      EXPECT_EQ(shown, throughout) << c.name << ": " << owners;
    } else if (c.strength < 10 && c.late) {
      EXPECT_EQ(shown.size(), 1u) << c.name << ": the weaker driver steered";
      EXPECT_FALSE(shown.front().second) << c.name;
    } else if (c.strength < 10) {
      // Started with the others: the plant waits for every driver it discovered (at most 2 s),
      // so both are admitted and the scripted one steers throughout. Should this one's thread
      // not even have joined by then (a busy machine), the stronger scripted one is heard only
      // after the start: it joins under way, and the weaker steers until it takes over.
      EXPECT_FALSE(shown.back().second) << c.name << ": the weaker driver steers at the end";
      EXPECT_LE(shown.size(), 2u) << c.name << ": more than one hand-over";
    } else {
      EXPECT_TRUE(shown.back().second)
          << c.name << ": the stronger driver does not steer at the end";
      if (!c.late) {
        // Started with the others: heard at the barrier (the plant waits for every driver it
        // discovered), it steers from step 0; should its thread not have joined by then (a busy
        // machine), it is ready only after the start: then one hand-over, to it, at once.
        EXPECT_LE(shown.size(), 2u) << c.name << ": more than one hand-over";
        EXPECT_TRUE(shown.size() == 1 || !shown.front().second) << c.name;
      }
    }
    const nlohmann::json account = summary["plant"]["inputs"]["driver"];
    for (const auto& [kind, n] : account["refused"].items()) {
      EXPECT_EQ(n, 0) << c.name << ": commands refused as " << kind;
    }
    EXPECT_EQ(account["held"], 0) << c.name;
  }
}

// Fast DDS 2.9's authentication handshake between two secured participants sometimes stalls for
// good: each discovered the other, neither ever hears the other. A joiner that never hears its
// plant joins again with a new participant (node::kUnheardPlantRejoin), whose handshake is new.
TEST(MemoryRun, ASecuredJoinerThatNeverHearsItsPlantJoinsAgainAndTheRunIsTheInProcessOne) {
  const std::string scenario = Source("scenarios/paper/step.yaml");
  const std::string in_process = RunInProcess(scenario, "rejoin");
  for (const std::string role : {"monitor", "road"}) {
    SCOPED_TRACE(role);
    Faults f;
    f.secured = true;
    f.severed = role;
    MemoryRun m;
    const std::string log = LogOf([&] { m = RunInMemory(scenario, "rejoin_" + role, false, f); });
    for (const auto& [r, code] : m.codes) EXPECT_EQ(code, 0) << r << "\n" << log;
    ExpectSameRecording(in_process, m.dir);
    EXPECT_NE(log.find("the plant of run mem was discovered 8 s ago but not one of its messages "
                       "arrived; with DDS Security, most likely the authentication handshake "
                       "between the two participants stalled"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("joining again with a new participant (1 of 2)"), std::string::npos) << log;
    EXPECT_EQ(log.find("(2 of 2)"), std::string::npos) << log;
    // Once, at 8 s of simulated time: the rest of the run in lockstep takes none.
    EXPECT_GE(m.sim_seconds, 8.0);
    EXPECT_LT(m.sim_seconds, 8.5);
  }
}

TEST(MemoryRun, ASecuredJoinerThatHearsNoPlantAfterTwoRejoinsFailsAtTheBarrierNamingIt) {
  Faults f;
  f.secured = true;
  f.severed = "monitor";
  f.severed_for_good = true;
  MemoryRun m;
  const std::string log = LogOf(
      [&] { m = RunInMemory(Source("scenarios/paper/step.yaml"), "rejoin_fails", false, f); });
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 1) << role;
  EXPECT_NE(log.find("joining again with a new participant (2 of 2)"), std::string::npos) << log;
  EXPECT_EQ(log.find("(3 of 2)"), std::string::npos) << log;
  // The plant names the monitor it never heard.
  EXPECT_NE(log.find("failed: start-up barrier: timed out waiting for monitor."), std::string::npos)
      << log;
  // The monitor's last participant waits the whole barrier (joined at 16 s), then names the
  // plant it never heard, and the handshake as a cause.
  EXPECT_NE(log.find("timed out waiting for plant. Discovered: "), std::string::npos) << log;
  EXPECT_NE(log.find("or the DDS Security handshake between the two stalled"), std::string::npos)
      << log;
  EXPECT_GE(m.sim_seconds, 46.0);
  EXPECT_LT(m.sim_seconds, 49.0);
}

TEST(MemoryRun, WithoutSecurityAJoinerThatNeverHearsItsPlantDoesNotJoinAgain) {
  // Unsecured, a plant discovered but never heard is another QoS file or version: a new
  // participant would not change that.
  Faults f;
  f.severed = "monitor";
  MemoryRun m;
  const std::string log =
      LogOf([&] { m = RunInMemory(Source("scenarios/paper/step.yaml"), "no_rejoin", false, f); });
  for (const auto& [role, code] : m.codes) EXPECT_EQ(code, 1) << role;
  EXPECT_EQ(log.find("joining again"), std::string::npos) << log;
  EXPECT_EQ(log.find("DDS Security"), std::string::npos) << log;
  EXPECT_NE(log.find("timed out waiting for plant. Discovered: "), std::string::npos) << log;
  // The barrier's 30 s; a joiner that hears the plant's abort may listen up to 2 s more for
  // another plant of the run id (Control::FromPlant).
  EXPECT_GE(m.sim_seconds, 30.0);
  EXPECT_LT(m.sim_seconds, 33.0);
}

TEST(MemoryRun, AKilledOptionalMonitorIsAnEventAndTheRunGoesOn) {
  // `monitor: optional`: the monitor killed at step 2000; plant, road and driver finish, and
  // the plant's report (what a monitor that joins later records) has the event.
  const std::string scenario = Source("scenarios/paper/step.yaml");
  Faults f;
  f.overrides = {"monitor=optional"};
  msg::PlantReport report;
  const MemoryRun m =
      RunInMemory(scenario, "optional_monitor_killed", false, f, [&](SimWorld* world, Joined* bus) {
        // A reader of the states that stays to the end (one that left would be an event too).
        Reader<msg::VehicleState> states(bus);
        msg::VehicleState s;
        while (!states.Take(&s, 1s) || s.header().step() < 2000) {
        }
        world->Kill("monitor");
        // Reading on (a reader that stops reading holds the plant back), until the report.
        Reader<msg::PlantReport> reports(bus);
        while (!reports.Take(&report, 10ms)) {
          while (states.TryTake(&s)) {
          }
        }
      });
  EXPECT_EQ(m.codes.at("monitor"), 137);
  EXPECT_EQ(m.codes.at("plant"), 0);
  EXPECT_EQ(m.codes.at("road"), 0);
  EXPECT_EQ(m.codes.at("driver"), 0);
  ASSERT_EQ(report.events(), 1u);
  EXPECT_EQ(report.event()[0].kind(), msg::kEventPeerVanished);
  EXPECT_EQ(report.event()[0].role(), msg::kRoleMonitor);
  // At the monitor's participant lease (2 s simulated after the kill), with the progress.
  EXPECT_GT(report.event()[0].step(), 2000u);
}

TEST(MemoryRun, AnOptionalMonitorThatJoinsLateRecordsFromWhereItJoined) {
  // With `monitor: optional` the run starts without a monitor; one that joins once the plant
  // is at step 3000 records part files from there, as a restarted monitor does.
  const std::string scenario = Source("scenarios/paper/step.yaml");
  node::NodeOptions options;
  options.run_id = "mem";
  const cli::RoleScenario l = cli::LoadRoleScenario(scenario, {"monitor=optional"}, &options);
  const cli::PlantSetup plant = cli::PlantSetupOf(l);
  const driver_node::DriverRun driver = cli::DriverRunOf(l, {});
  const std::string dir = Dir("late_monitor");
  monitor_node::MonitorRun monitor = cli::MonitorRunOf(l, dir);
  monitor.quiet = true;
  SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto road_bus = world.Join("road", "mem");
  auto driver_bus = world.Join("driver", "mem");
  auto monitor_bus = world.Join("monitor", "mem");
  world.Hold();  // until every role is spawned
  world.Spawn("plant", [&] { return plant_node::RunPlant(plant_bus.get(), options, plant.run); });
  world.Spawn("road", [&] {
    return road_node::RunRoad(road_bus.get(), options, l.grid, l.hash, cli::RoadProfileOf(l));
  });
  world.Spawn("driver", [&] { return driver_node::RunDriver(driver_bus.get(), options, driver); });
  world.Spawn("monitor", [&] {
    AwaitState(monitor_bus.get(), 3000);
    return monitor_node::RunMonitor(monitor_bus.get(), options, monitor);
  });
  world.Release();
  const std::map<std::string, int> codes = world.JoinAll();
  EXPECT_EQ(codes.at("plant"), 0);
  EXPECT_EQ(codes.at("road"), 0);
  EXPECT_EQ(codes.at("driver"), 0);
  EXPECT_EQ(codes.at("monitor"), 1);  // a recording with a gap is incomplete
  const nlohmann::json recording = Json(dir + "/summary.json")["recording"];
  EXPECT_FALSE(recording["complete"].get<bool>());
  const std::uint64_t joined = recording["joined_at_step"].get<std::uint64_t>();
  EXPECT_GT(joined, 3000u);
  EXPECT_EQ(recording["trace_file"], "trace.from" + std::to_string(joined) + ".csv");
  EXPECT_TRUE(fs::exists(dir + "/" + recording["trace_file"].get<std::string>()));
  EXPECT_FALSE(fs::exists(dir + "/trace.csv"));
}

}  // namespace
}  // namespace roadrig::runtime
