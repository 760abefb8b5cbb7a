// The contract of the bus seam (runtime/bus.h, deploy/qos/local.xml), one suite run on both of
// its implementations: the in-memory bus on its simulated clock (runtime/memory_bus.h) and Fast
// DDS over the project's QoS file (runtime/dds_bus.h). The same cases through the same BusWorld,
// so that the in-memory bus, on which the roles' protocol tests run, cannot drift from the
// middleware the processes run on.
//
// A process of a case is either joined by the case itself (its bus and endpoints live in the
// case's body; destroying them is the process leaving in good order) or a peer: a process of its
// own that writes one topic until it is stopped or killed as SIGKILL kills. On Fast DDS a peer is
// this binary started again (PeerEnvironment), so that a kill leaves no goodbye and only the
// leases tell it. Each Fast DDS case has its own domain id (10-19) and run id.

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "runtime/bus.h"
#include "runtime/dds_bus.h"
#include "runtime/header.h"
#include "runtime/memory_bus.h"
#include "runtime/node_common.h"

namespace roadrig::runtime {
namespace {

using namespace std::chrono_literals;

// For what must happen: Fast DDS discovery and delivery on a busy 2-core machine take a small
// part of it; on the simulated clock it costs nothing.
constexpr std::chrono::nanoseconds kPatience = 10s;
// For what must not happen: a sample that would come (Fast DDS between the processes of one
// host: well under 10 ms) comes within it.
constexpr std::chrono::nanoseconds kQuiet = 500ms;
// The blocking take or sleep between two checks of a condition that no call waits for.
constexpr std::chrono::nanoseconds kPoll = 20ms;
// The depth of the lockstep topics (deploy/qos/local.xml, KEEP_ALL 1024).
constexpr int kLockstepDepth = 1024;
// The writer's max_blocking_time of the lockstep profiles.
constexpr std::chrono::nanoseconds kMaxBlocking = 100ms;
constexpr std::int64_t kStepNs = 1000000;

// Sample `step` of topic T in run `run_id`; a driver's command carries its writer's strength.
template <class T>
T MakeSample(const std::string& run_id, std::uint64_t step, std::uint32_t strength = 0) {
  T sample;
  sample.header(
      msg::MakeHeader(run_id, step, static_cast<std::int64_t>(step) * kStepNs, msg::kRolePlant));
  if constexpr (std::is_same_v<T, msg::DriverCommand>) sample.ownership_strength(strength);
  return sample;
}

// What a peer process does: writes sample 0, 1, 2, ... of `topic` every `period` on its bus's
// clock until it is stopped or killed (or a minute has passed: no peer outlives its test).
struct PeerSpec {
  TopicId topic = TopicId::kRoad;
  std::uint32_t strength = 0;
  std::chrono::milliseconds period{10};
};

int RunPeer(Joined* bus, const PeerSpec& spec) {
  return WithTopicType(spec.topic, [&](auto* type) {
    using T = std::remove_pointer_t<decltype(type)>;
    Writer<T> writer(bus, spec.strength);
    Clock& clock = bus->clock();
    const TimePoint end = clock.Now() + std::chrono::minutes(1);
    TimePoint next = clock.Now();
    for (std::uint64_t k = 0; !bus->stop_requested() && next < end; ++k) {
      writer.Write(MakeSample<T>(bus->run_id(), k, spec.strength));  // refused when held up
      next += spec.period;
      clock.SleepUntil(next);
    }
    return 0;
  });
}

// The processes of one case, on one of the two buses.
class BusWorld {
 public:
  virtual ~BusWorld() = default;
  // The bus of process `process` in the partition of `run_id`, for the case's body. Its
  // endpoints must go before it; both gone, the process has left in good order.
  virtual std::unique_ptr<Joined> Join(const std::string& process, const std::string& run_id) = 0;
  // Starts `process`, a process of its own in `run_id` that runs RunPeer (from Run's body).
  virtual void StartPeer(const std::string& process, const std::string& run_id,
                         const PeerSpec& spec) = 0;
  // Kills the peer `process` as SIGKILL does: no goodbye, its leases end.
  virtual void Kill(const std::string& process) = 0;
  // Runs the case's body where bus calls may block; then stops the peers still running.
  virtual void Run(const std::function<void()>& body) = 0;
  // The clock of the buses.
  virtual Clock& clock() = 0;
};

// --- In memory -------------------------------------------------------------------------------

// The simulated clock of a SimWorld, for an actor.
class SimWorldClock final : public Clock {
 public:
  explicit SimWorldClock(SimWorld* world) : world_(world) {}
  TimePoint Now() const override { return world_->Now(); }
  void SleepUntil(TimePoint deadline) override { world_->SleepUntil(deadline); }

 private:
  SimWorld* world_;
};

// The body and the peers are actors of the SimWorld: a blocking call moves the simulated clock
// only on an actor's thread, once every actor waits.
class MemWorld final : public BusWorld {
 public:
  std::unique_ptr<Joined> Join(const std::string& process, const std::string& run_id) override {
    return world_.Join(process, run_id);
  }
  void StartPeer(const std::string& process, const std::string& run_id,
                 const PeerSpec& spec) override {
    peer_buses_.push_back(world_.Join(process, run_id));
    Joined* bus = peer_buses_.back().get();
    running_.insert(process);
    world_.Spawn(process, [bus, spec] { return RunPeer(bus, spec); });
  }
  void Kill(const std::string& process) override {
    world_.Kill(process);
    running_.erase(process);
  }
  void Run(const std::function<void()>& body) override {
    world_.Spawn("body", [this, &body] {
      try {
        body();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "the body threw: " << e.what();
      }
      for (const std::string& process : running_) world_.Kill(process);
      running_.clear();
      return 0;
    });
    world_.JoinAll();
  }
  Clock& clock() override { return clock_; }

 private:
  SimWorld world_;  // outlives the buses
  SimWorldClock clock_{&world_};
  std::vector<std::unique_ptr<Joined>> peer_buses_;
  std::set<std::string> running_;
};

// --- Fast DDS --------------------------------------------------------------------------------

// The environment variable that makes this binary a peer: "PROCESS DOMAIN RUN TOPIC STRENGTH
// PERIOD_MS PARENT_PID".
constexpr const char* kPeerVariable = "ROADRIG_BUS_CONTRACT_PEER";

// The options of a process's bus, as runtime::JoinBus fills them for a lockstep process.
transport::BusOptions Options(int domain, const std::string& process, const std::string& run_id) {
  transport::BusOptions options;
  options.domain_id = domain;
  options.run_id = run_id;
  options.qos_file = ROADRIG_LOCAL_QOS;
  options.participant_name = "roadrig " + process;  // the bus appends " run RUN"
  return options;
}

// The options of a peer. It joins over UDP only, as a real-time process does (local.xml's
// roadrig_realtime_participant): a process SIGKILLed while it held the lock of its shared-memory
// port leaves that port locked, every send to it then waits 1 s, and its files stay in /dev/shm.
// The endpoints' QoS, the contract, is the same.
transport::BusOptions PeerOptions(int domain, const std::string& process,
                                  const std::string& run_id) {
  transport::BusOptions options = Options(domain, process, run_id);
  options.participant_profile = "roadrig_realtime_participant";
  return options;
}

// The peer's side: this binary started again by DdsWorld::StartPeer, with kPeerVariable set.
int RunPeerProcess(const std::string& text) {
  std::istringstream in(text);
  std::string process;
  std::string run_id;
  int domain = 0;
  int topic = 0;
  std::uint32_t strength = 0;
  long period_ms = 0;
  pid_t parent = 0;
  in >> process >> domain >> run_id >> topic >> strength >> period_ms >> parent;
  if (!in) {
    std::fprintf(stderr, "%s: cannot read '%s'\n", kPeerVariable, text.c_str());
    return 2;
  }
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with its test
  if (::getppid() != parent) return 3;
  node::InstallStopHandlers();  // SIGTERM: stop_requested()
  try {
    DdsBus bus(PeerOptions(domain, process, run_id));
    return RunPeer(&bus, PeerSpec{static_cast<TopicId>(topic), strength,
                                  std::chrono::milliseconds(period_ms)});
  } catch (const Error& e) {
    std::fprintf(stderr, "peer %s: %s\n", process.c_str(), e.what());
    return 1;
  }
}

// In a peer, the binary's tests never run: it is a peer until it ends.
class PeerEnvironment final : public ::testing::Environment {
 public:
  void SetUp() override {
    const char* spec = std::getenv(kPeerVariable);
    if (spec != nullptr) std::_Exit(RunPeerProcess(spec));
  }
};
[[maybe_unused]] ::testing::Environment* const kPeerEnvironment =
    ::testing::AddGlobalTestEnvironment(new PeerEnvironment);

// The body runs on the test's thread; a peer is a child process; a kill is SIGKILL.
class DdsWorld final : public BusWorld {
 public:
  explicit DdsWorld(int domain) : domain_(domain) {
    // The project's file only, never a DEFAULT_FASTRTPS_PROFILES.xml of the working directory.
    ::setenv("SKIP_DEFAULT_XML", "1", 1);
    // The processes of a case that live in this one talk over the transports, as the roles'
    // processes do. Fast DDS 2.9.1's intraprocess delivery loses samples where the transports do
    // not: a KEEP_ALL reader that was full never gets those its writer held meanwhile (the
    // 1025th on, in AReaderThatNeverTakesHoldsUpTheWriterAndLosesNothingItAccepted).
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  }
  ~DdsWorld() override { StopPeers(); }
  std::unique_ptr<Joined> Join(const std::string& process, const std::string& run_id) override {
    return std::make_unique<DdsBus>(Options(domain_, process, run_id));
  }
  void StartPeer(const std::string& process, const std::string& run_id,
                 const PeerSpec& spec) override {
    std::ostringstream variable;
    variable << kPeerVariable << "=" << process << " " << domain_ << " " << run_id << " "
             << static_cast<int>(spec.topic) << " " << spec.strength << " " << spec.period.count()
             << " " << ::getpid();
    std::vector<std::string> env{variable.str()};
    for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::string exe(4096, '\0');
    const ssize_t n = ::readlink("/proc/self/exe", exe.data(), exe.size() - 1);
    ASSERT_GT(n, 0);
    exe.resize(static_cast<std::size_t>(n));
    std::string filter = "--gtest_filter=*";
    std::vector<char*> argv{exe.data(), filter.data(), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    // Its test runner's banner is noise; its errors (stderr) are not.
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int e = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ASSERT_EQ(e, 0) << "cannot start peer " << process;
    peers_[process] = pid;
  }
  void Kill(const std::string& process) override {
    const auto it = peers_.find(process);
    ASSERT_NE(it, peers_.end()) << process << " is no peer";
    ::kill(it->second, SIGKILL);
    int status = 0;
    ::waitpid(it->second, &status, 0);
    peers_.erase(it);
  }
  void Run(const std::function<void()>& body) override {
    body();
    StopPeers();
  }
  Clock& clock() override { return clock_; }

 private:
  // SIGTERM, then up to 10 s to leave in good order (exit code 0); a peer that ended before
  // says how.
  void StopPeers() {
    for (const auto& [process, pid] : peers_) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "peer " << process << " ended before its test did: " << Describe(status);
        continue;
      }
      ::kill(pid, SIGTERM);
      const TimePoint deadline = clock_.Now() + 10s;
      pid_t reaped = 0;
      while ((reaped = ::waitpid(pid, &status, WNOHANG)) == 0 && clock_.Now() < deadline) {
        clock_.SleepUntil(clock_.Now() + kPoll);
      }
      if (reaped == 0) {
        ADD_FAILURE() << "peer " << process << " did not stop on SIGTERM within 10 s";
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
      } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        ADD_FAILURE() << "peer " << process << " stopped badly: " << Describe(status);
      }
    }
    peers_.clear();
  }
  static std::string Describe(int status) {
    if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
    return "status " + std::to_string(status);
  }

  int domain_;
  WallClock clock_;
  std::map<std::string, pid_t> peers_;
};

// --- The cases -------------------------------------------------------------------------------

// The two implementations of the seam.
enum class Impl { kMemBus, kDdsBus };
void PrintTo(Impl impl, std::ostream* out) {
  *out << (impl == Impl::kMemBus ? "SimWorld" : "FastDds");
}

class BusContract : public ::testing::TestWithParam<Impl> {
 protected:
  // The world of a case; `domain`: its own Fast DDS domain id.
  std::unique_ptr<BusWorld> World(int domain) const {
    if (GetParam() == Impl::kMemBus) return std::make_unique<MemWorld>();
    return std::make_unique<DdsWorld>(domain);
  }
  // A run id of its own: of this case and this test process.
  static std::string RunId(const std::string& name) {
    return name + "-" + std::to_string(::getpid());
  }
};

// Takes from `reader` (each take blocking up to kPoll, the samples dropped) until `done()`, or
// `patience` passed on `clock`; whether `done()` came true.
template <class T, class Done>
bool TakeUntil(Reader<T>* reader, Clock* clock, Done done,
               std::chrono::nanoseconds patience = kPatience) {
  const TimePoint deadline = clock->Now() + patience;
  T dropped;
  for (;;) {
    if (done()) return true;
    if (clock->Now() >= deadline) return false;
    reader->Take(&dropped, kPoll);
  }
}

// The same, sleeping kPoll on `clock` between the checks.
template <class Done>
bool WaitUntil(Clock* clock, Done done, std::chrono::nanoseconds patience = kPatience) {
  const TimePoint deadline = clock->Now() + patience;
  for (;;) {
    if (done()) return true;
    if (clock->Now() >= deadline) return false;
    clock->SleepUntil(clock->Now() + kPoll);
  }
}

// What `bus` knows of the participant of `process` in `run_id`.
std::optional<Participant> Find(Joined* bus, const std::string& process,
                                const std::string& run_id) {
  const std::string name = ParticipantName("roadrig " + process, run_id);
  for (const Participant& p : bus->Participants()) {
    if (p.name == name) return p;
  }
  return std::nullopt;
}

// Takes until a command of a writer of `strength` is taken.
bool TakeUntilStrength(Reader<msg::DriverCommand>* reader, Clock* clock, std::uint32_t strength) {
  const TimePoint deadline = clock->Now() + kPatience;
  msg::DriverCommand command;
  while (clock->Now() < deadline) {
    if (reader->Take(&command, kPoll) && command.ownership_strength() == strength) return true;
  }
  return false;
}

// Takes until `run` samples in a row are of `strength`; `others`: how many of another strength
// came between the first of `strength` and that run.
bool TakeUntilSteady(Reader<msg::DriverCommand>* reader, Clock* clock, std::uint32_t strength,
                     int run, int* others) {
  const TimePoint deadline = clock->Now() + kPatience;
  msg::DriverCommand command;
  int in_a_row = 0;
  *others = 0;
  while (clock->Now() < deadline && in_a_row < run) {
    if (!reader->Take(&command, kPoll)) continue;
    if (command.ownership_strength() == strength) {
      ++in_a_row;
    } else {
      in_a_row = 0;
      ++*others;
    }
  }
  return in_a_row >= run;
}

// road, state: reliable, KEEP_ALL. A burst within the depth, written before the reader takes
// any, arrives whole, in order, once.
template <class T>
void ExpectBurstInOrder(Joined* from, Joined* to) {
  SCOPED_TRACE(TopicName(TopicOf<T>::kId));
  constexpr std::uint64_t kBurst = 1000;
  Writer<T> writer(from);
  Reader<T> reader(to);
  ASSERT_TRUE(writer.WaitForReaders(1, kPatience));
  for (std::uint64_t k = 0; k < kBurst; ++k) {
    ASSERT_TRUE(writer.Write(MakeSample<T>(from->run_id(), k))) << "sample " << k;
  }
  for (std::uint64_t k = 0; k < kBurst; ++k) {
    T got;
    ASSERT_TRUE(reader.Take(&got, kPatience)) << "sample " << k << " lost";
    ASSERT_EQ(got.header().step(), k);
    ASSERT_EQ(msg::RunId(got.header()), from->run_id());
  }
  T extra;
  EXPECT_FALSE(reader.Take(&extra, kQuiet)) << "sample " << extra.header().step() << " twice";
}

TEST_P(BusContract, KeepAllTopicsDeliverEverySampleOfABurstInOrder) {
  auto world = World(10);
  const std::string run = RunId("burst");
  world->Run([&] {
    auto producer = world->Join("producer", run);
    auto plant = world->Join("plant", run);
    ExpectBurstInOrder<msg::RoadSample>(producer.get(), plant.get());
    ExpectBurstInOrder<msg::VehicleState>(plant.get(), producer.get());
  });
}

TEST_P(BusContract, ALateReaderGetsTheLastSampleOfEachWriterWrittenBeforeItExisted) {
  // progress: transient local, KEEP_LAST 1. status: the same per writer, the reader keeping 32.
  auto world = World(11);
  const std::string run = RunId("late");
  world->Run([&] {
    auto plant = world->Join("plant", run);
    auto road = world->Join("road", run);
    Writer<msg::Progress> progress(plant.get());
    Writer<msg::ProcessStatus> plant_status(plant.get());
    Writer<msg::ProcessStatus> road_status(road.get());
    for (std::uint64_t k = 1; k <= 5; ++k) {
      ASSERT_TRUE(progress.Write(MakeSample<msg::Progress>(run, k)));
      ASSERT_TRUE(plant_status.Write(MakeSample<msg::ProcessStatus>(run, k)));
      ASSERT_TRUE(road_status.Write(MakeSample<msg::ProcessStatus>(run, 100 + k)));
    }
    auto monitor = world->Join("monitor", run);
    Reader<msg::Progress> late_progress(monitor.get());
    Reader<msg::ProcessStatus> late_status(monitor.get());
    msg::Progress p;
    ASSERT_TRUE(late_progress.Take(&p, kPatience)) << "no progress for a late reader";
    EXPECT_EQ(p.header().step(), 5u);
    EXPECT_FALSE(late_progress.Take(&p, kQuiet)) << "also step " << p.header().step();
    std::set<std::uint64_t> steps;
    msg::ProcessStatus s;
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(late_status.Take(&s, kPatience))
          << "only steps " << ::testing::PrintToString(steps);
      steps.insert(s.header().step());
    }
    EXPECT_EQ(steps, (std::set<std::uint64_t>{5, 105}));
    EXPECT_FALSE(late_status.Take(&s, kQuiet)) << "also step " << s.header().step();
  });
}

TEST_P(BusContract, ALateProgressReaderHoldsOneSampleOfTwoWriters) {
  // KEEP_LAST 1 is the reader's depth too: two plants' last progress (a run id taken twice), one
  // sample held. What a late joiner is handed is held to the same depth as what comes later.
  auto world = World(19);
  const std::string run = RunId("depth");
  world->Run([&] {
    auto first = world->Join("plant", run);
    auto second = world->Join("second_plant", run);
    Writer<msg::Progress> a(first.get());
    Writer<msg::Progress> b(second.get());
    ASSERT_TRUE(a.Write(MakeSample<msg::Progress>(run, 7)));
    ASSERT_TRUE(b.Write(MakeSample<msg::Progress>(run, 9)));
    auto monitor = world->Join("monitor", run);
    Reader<msg::Progress> late(monitor.get());
    // Both writers matched and their last samples there to be handed over.
    ASSERT_TRUE(WaitUntil(&world->clock(), [&] { return late.matched() == 2; }));
    world->clock().SleepUntil(world->clock().Now() + kQuiet);
    const int held = late.TakeAll([](const msg::Progress&, const SampleInfo&) {});
    EXPECT_EQ(held, 1);
  });
}

TEST_P(BusContract, TheStrongestAliveDriverSteersAndTheWeakerTakesOverWhenItIsKilled) {
  // driver: exclusive ownership. A scripted driver (strength 1) and a person (10), each a
  // process of its own writing every 10 ms.
  constexpr std::uint32_t kScripted = 1;
  constexpr std::uint32_t kPerson = 10;
  auto world = World(12);
  const std::string run = RunId("owner");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto plant = world->Join("plant", run);
    Reader<msg::DriverCommand> commands(plant.get());
    world->StartPeer("scripted", run, {TopicId::kDriver, kScripted});
    world->StartPeer("person", run, {TopicId::kDriver, kPerson});
    ASSERT_TRUE(TakeUntilStrength(&commands, clock, kPerson)) << "the person never steered";
    // At the switch Fast DDS may still hand over a sample of the weaker writer after the
    // stronger's first (seen once in some hundreds of runs beside the whole suite); what the
    // plant integrated at a hand-over is what its record shows (docs/protocol.md). Then the
    // stronger alone.
    int others = 0;
    ASSERT_TRUE(TakeUntilSteady(&commands, clock, kPerson, 5, &others));
    EXPECT_LE(others, 2) << "the weaker went on steering beside the stronger";
    msg::DriverCommand c;
    for (int i = 0; i < 30; ++i) {
      ASSERT_TRUE(commands.Take(&c, kPatience));
      ASSERT_EQ(c.ownership_strength(), kPerson) << "the weaker steered beside the stronger";
    }
    world->Kill("person");
    // Its samples written before the kill, then (after its liveliness lease) the scripted one's.
    ASSERT_TRUE(TakeUntilStrength(&commands, clock, kScripted)) << "nobody took over";
    for (int i = 0; i < 30; ++i) {
      ASSERT_TRUE(commands.Take(&c, kPatience));
      ASSERT_EQ(c.ownership_strength(), kScripted);
    }
  });
}

TEST_P(BusContract, AStrongerDriverThatHasNotWrittenYetDoesNotSilenceTheOwner) {
  // Ownership goes to a stronger writer with its first sample (DDS: the strongest alive writer
  // of those that wrote the instance). A person's driver process that is there, alive, but not
  // yet engaged leaves the scripted driver steering.
  if (GetParam() == Impl::kMemBus) {
    GTEST_SKIP() << "divergence: on the in-memory bus the strongest alive writer owns the topic "
                    "from its creation, written or not. MemoryRun's two drivers admitted at the "
                    "barrier rely on it (the stronger steers from step 0); over DDS their first "
                    "commands race, as the plant cannot tell which driver is the stronger before "
                    "it has a command of each (its control messages carry no strength)";
  }
  constexpr std::uint32_t kScripted = 1;
  constexpr std::uint32_t kPerson = 10;
  auto world = World(13);
  const std::string run = RunId("silent");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto plant = world->Join("plant", run);
    Reader<msg::DriverCommand> commands(plant.get());
    world->StartPeer("scripted", run, {TopicId::kDriver, kScripted});
    ASSERT_TRUE(TakeUntilStrength(&commands, clock, kScripted));
    auto person = world->Join("person", run);
    Writer<msg::DriverCommand> silent(person.get(), kPerson);
    ASSERT_TRUE(silent.WaitForReaders(1, kPatience));
    ASSERT_TRUE(TakeUntil(&commands, clock, [&] {
      return commands.matched() == 2 && commands.alive_writers() == 2;
    }));
    commands.TakeAll([](const msg::DriverCommand&, const SampleInfo&) {});
    msg::DriverCommand c;
    for (int i = 0; i < 10; ++i) {
      ASSERT_TRUE(commands.Take(&c, kPatience)) << "the scripted driver was silenced";
      ASSERT_EQ(c.ownership_strength(), kScripted);
    }
    // Its first sample makes the person the owner.
    ASSERT_TRUE(silent.Write(MakeSample<msg::DriverCommand>(run, 0, kPerson)));
    ASSERT_TRUE(TakeUntilStrength(&commands, clock, kPerson));
    EXPECT_FALSE(commands.Take(&c, kQuiet) && c.ownership_strength() == kScripted)
        << "the weaker steered beside the stronger";
  });
}

TEST_P(BusContract, AKilledWritersLivelinessEndsBeforeItsParticipantLeaves) {
  // road: writer liveliness (200 ms); the participant's lease (600 ms) ends its match. Lockstep
  // tells a vanished peer by the first, before its endpoints leave.
  auto world = World(14);
  const std::string run = RunId("lease");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto plant = world->Join("plant", run);
    Reader<msg::RoadSample> road(plant.get());
    world->StartPeer("road", run, {TopicId::kRoad});
    msg::RoadSample s;
    ASSERT_TRUE(road.Take(&s, kPatience)) << "the road never wrote";
    ASSERT_TRUE(TakeUntil(&road, clock, [&] { return road.alive_writers() == 1; }));
    EXPECT_EQ(road.matched(), 1);
    world->Kill("road");
    int matched_when_not_alive = -1;
    ASSERT_TRUE(TakeUntil(&road, clock, [&] {
      if (road.alive_writers() != 0) return false;
      matched_when_not_alive = road.matched();
      return true;
    })) << "the killed road stays alive";
    EXPECT_EQ(matched_when_not_alive, 1) << "its liveliness ended only with its match";
    ASSERT_TRUE(TakeUntil(&road, clock, [&] { return road.matched() == 0; }))
        << "the killed road's writer stays matched";
    // Discovery tells it left on its lease: it said no goodbye.
    ASSERT_TRUE(WaitUntil(clock, [&] {
      const auto p = Find(plant.get(), "road", run);
      return p && p->left;
    })) << "the killed road is not told as gone";
    EXPECT_TRUE(Find(plant.get(), "road", run)->lease_ended);
  });
}

TEST_P(BusContract, ABusOfAnotherRunHearsNothingOfThisRunsWriter) {
  // The run id is the partition: a process of another run on the same domain discovers this
  // run's processes but matches none of their endpoints.
  auto world = World(15);
  const std::string run = RunId("ours");
  const std::string other = RunId("theirs");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto road = world->Join("road", run);
    auto plant = world->Join("plant", run);
    auto stranger = world->Join("stranger", other);
    Writer<msg::RoadSample> writer(road.get());
    Reader<msg::RoadSample> reader(plant.get());
    Reader<msg::RoadSample> outsider(stranger.get());
    ASSERT_TRUE(writer.WaitForReaders(1, kPatience));
    ASSERT_TRUE(WaitUntil(clock, [&] { return Find(stranger.get(), "road", run).has_value(); }))
        << "the stranger never discovered the road's process";
    // Discovery tells what the process is and of which run (what a barrier's timeout names).
    const Participant seen = *Find(stranger.get(), "road", run);
    EXPECT_TRUE(seen.roadrig);
    EXPECT_EQ(seen.role, msg::kRoleRoad);
    EXPECT_EQ(seen.process, "road");
    EXPECT_EQ(seen.run_id, run);
    ASSERT_TRUE(WaitUntil(clock, [&] { return Find(road.get(), "stranger", other).has_value(); }));
    const Participant no_role = *Find(road.get(), "stranger", other);
    EXPECT_TRUE(no_role.roadrig);
    EXPECT_EQ(no_role.role, msg::kRoleNone);
    EXPECT_EQ(no_role.run_id, other);
    for (std::uint64_t k = 0; k < 20; ++k) {
      ASSERT_TRUE(writer.Write(MakeSample<msg::RoadSample>(run, k)));
    }
    msg::RoadSample s;
    for (std::uint64_t k = 0; k < 20; ++k) ASSERT_TRUE(reader.Take(&s, kPatience));
    EXPECT_TRUE(writer.Flush(kPatience));
    EXPECT_FALSE(outsider.Take(&s, kQuiet))
        << "another run's reader took step " << s.header().step();
    EXPECT_EQ(outsider.matched(), 0);
    EXPECT_EQ(writer.matched(), 1);
  });
}

TEST_P(BusContract, ARemovedWriterAndAProcessThatLeftLeaveTheReader) {
  // A writer deleted (its process goes on), then a process that leaves in good order: their
  // endpoints leave the reader at once, not on a lease, and discovery tells the process gone.
  auto world = World(16);
  const std::string run = RunId("leave");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto plant = world->Join("plant", run);
    auto road = world->Join("road", run);
    Reader<msg::RoadSample> samples(plant.get());
    const auto heard = [&](Writer<msg::RoadSample>* writer) {
      msg::RoadSample s;
      return writer->WaitForReaders(1, kPatience) &&
             writer->Write(MakeSample<msg::RoadSample>(run, 0)) && samples.Take(&s, kPatience) &&
             TakeUntil(&samples, clock,
                       [&] { return samples.matched() == 1 && samples.alive_writers() == 1; });
    };
    auto writer = std::make_unique<Writer<msg::RoadSample>>(road.get());
    ASSERT_TRUE(heard(writer.get()));
    writer.reset();
    ASSERT_TRUE(TakeUntil(&samples, clock, [&] { return samples.matched() == 0; }))
        << "a deleted writer stays matched";
    EXPECT_EQ(samples.alive_writers(), 0);
    writer = std::make_unique<Writer<msg::RoadSample>>(road.get());
    ASSERT_TRUE(heard(writer.get())) << "a new writer of the same process is not heard";
    writer.reset();
    road.reset();
    ASSERT_TRUE(TakeUntil(&samples, clock, [&] { return samples.matched() == 0; }))
        << "the writer of a process that left stays matched";
    ASSERT_TRUE(WaitUntil(clock, [&] {
      const auto p = Find(plant.get(), "road", run);
      return p && p->left;
    })) << "the road is not told as gone";
    EXPECT_FALSE(Find(plant.get(), "road", run)->lease_ended) << "it said it was leaving";
  });
}

// Writes samples 0, 1, ... of the state topic to a reader that never takes, until a Write is
// refused (at most 4 times the depth); the number accepted and how long the refused one took.
struct HeldUp {
  int accepted = 0;
  bool refused = false;
  std::chrono::nanoseconds blocked{0};
};
HeldUp WriteUntilRefused(Writer<msg::VehicleState>* writer, Clock* clock, const std::string& run) {
  HeldUp out;
  for (int k = 0; k < 4 * kLockstepDepth; ++k) {
    const TimePoint start = clock->Now();
    if (!writer->Write(MakeSample<msg::VehicleState>(run, static_cast<std::uint64_t>(k)))) {
      out.refused = true;
      out.blocked = clock->Now() - start;
      return out;
    }
    ++out.accepted;
  }
  return out;
}

TEST_P(BusContract, AReaderThatNeverTakesHoldsUpTheWriterAndLosesNothingItAccepted) {
  // state: KEEP_ALL 1024. Back-pressure: a Write held up for max_blocking_time (100 ms), then
  // refused; every sample accepted before arrives once the reader takes, in order. It begins
  // once the reader holds its depth; Fast DDS's writer keeps a KEEP_ALL history of its own (the
  // writer profile's resource limits) and holds another depth first, unacknowledged.
  auto world = World(17);
  const std::string run = RunId("held");
  world->Run([&] {
    Clock* clock = &world->clock();
    auto plant = world->Join("plant", run);
    auto monitor = world->Join("monitor", run);
    Writer<msg::VehicleState> writer(plant.get());
    Reader<msg::VehicleState> reader(monitor.get());
    ASSERT_TRUE(writer.WaitForReaders(1, kPatience));
    const HeldUp held = WriteUntilRefused(&writer, clock, run);
    ASSERT_TRUE(held.refused) << held.accepted << " samples accepted, none refused";
    if (GetParam() == Impl::kMemBus) {
      EXPECT_EQ(held.accepted, kLockstepDepth);
      EXPECT_TRUE(writer.Flush(kQuiet)) << "accepted samples are not acknowledged";
    } else {
      EXPECT_GE(held.accepted, kLockstepDepth);
      EXPECT_LE(held.accepted, 2 * kLockstepDepth);
    }
    EXPECT_GE(held.blocked, kMaxBlocking);
    EXPECT_LT(held.blocked, 2s) << "held up without bound";
    msg::VehicleState s;
    for (int k = 0; k < held.accepted; ++k) {
      ASSERT_TRUE(reader.Take(&s, kPatience)) << "accepted sample " << k << " lost";
      ASSERT_EQ(s.header().step(), static_cast<std::uint64_t>(k));
    }
    EXPECT_FALSE(reader.Take(&s, kQuiet))
        << "the refused sample arrived: step " << s.header().step();
  });
}

INSTANTIATE_TEST_SUITE_P(MemBus, BusContract, ::testing::Values(Impl::kMemBus));
INSTANTIATE_TEST_SUITE_P(DdsBus, BusContract, ::testing::Values(Impl::kDdsBus));

}  // namespace
}  // namespace roadrig::runtime
