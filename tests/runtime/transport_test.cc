// The DDS edge over real Fast DDS in one process: samples cross between two participants of one
// run, bit for bit; a run with another id on the same domain sees nothing of it (partitions);
// bad options are refused. Each test has its own domain id (from its pid) and run ids.

#include "runtime/transport.h"

#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "runtime/control.h"
#include "runtime/dds_bus.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/node_common.h"
#include "tests/support/test_support.h"

namespace roadrig::transport {
namespace {

using namespace std::chrono_literals;

BusOptions Options(const std::string& run_id) {
  ::setenv("SKIP_DEFAULT_XML", "1", 1);
  BusOptions o;
  o.domain_id = 20 + static_cast<int>(::getpid() % 200);
  o.run_id = run_id + "-" + std::to_string(::getpid());
  o.qos_file = testing::SourcePath("deploy/qos/local.xml");
  return o;
}

// The Fast DDS endpoints of `participant`, typed as a role types them.
template <class T>
std::unique_ptr<runtime::Writer<T>> WriterOn(DdsParticipant* participant) {
  return std::make_unique<runtime::Writer<T>>(DdsWriter<T>::Create(participant));
}
template <class T>
std::unique_ptr<runtime::Reader<T>> ReaderOn(DdsParticipant* participant) {
  return std::make_unique<runtime::Reader<T>>(DdsReader<T>::Create(participant));
}

msg::RoadSample Sample(std::uint64_t k, const std::string& run) {
  msg::RoadSample s;
  s.header(msg::MakeHeader(run, k, 1000000, msg::kRoleRoad));
  s.u_m({0.1 * static_cast<double>(k), 1.0 / 3.0, -2e-300, 0.0});
  s.ud_m_per_s({1.0, 2.0, 3.0, static_cast<double>(k)});
  return s;
}

TEST(Transport, SamplesCrossBetweenParticipantsOfOneRun) {
  auto a = DdsParticipant::Create(Options("a"));
  auto b = DdsParticipant::Create(Options("a"));
  auto writer = WriterOn<msg::RoadSample>(a.get());
  auto reader = ReaderOn<msg::RoadSample>(b.get());
  ASSERT_TRUE(writer->WaitForReaders(1, 5s)) << "no reader matched within 5 s";
  for (std::uint64_t k = 0; k < 50; ++k) ASSERT_TRUE(writer->Write(Sample(k, a->options().run_id)));
  for (std::uint64_t k = 0; k < 50; ++k) {
    msg::RoadSample got;
    ASSERT_TRUE(reader->Take(&got, 5s)) << "sample " << k;
    EXPECT_EQ(got.header().step(), k);  // in order, none lost
    EXPECT_EQ(got.u_m(), Sample(k, "").u_m());
    EXPECT_EQ(got.ud_m_per_s(), Sample(k, "").ud_m_per_s());
    EXPECT_EQ(msg::RunId(got.header()), a->options().run_id);
  }
  EXPECT_TRUE(writer->Flush(2s));
}

TEST(Transport, AnotherRunOnTheSameDomainSeesNothing) {
  auto a = DdsParticipant::Create(Options("a"));
  auto a_peer = DdsParticipant::Create(Options("a"));
  auto other = DdsParticipant::Create(Options("other"));
  auto writer = WriterOn<msg::RoadSample>(a.get());
  auto reader = ReaderOn<msg::RoadSample>(a_peer.get());
  auto stranger = ReaderOn<msg::RoadSample>(other.get());
  ASSERT_TRUE(writer->WaitForReaders(1, 5s));
  for (std::uint64_t k = 0; k < 20; ++k) writer->Write(Sample(k, a->options().run_id));
  msg::RoadSample got;
  ASSERT_TRUE(reader->Take(&got, 5s));
  EXPECT_FALSE(stranger->Take(&got, 500ms)) << "a reader of another run received a sample";
  EXPECT_EQ(writer->matched(), 1);  // only the reader of its own run
  EXPECT_EQ(stranger->matched(), 0);
}

TEST(Transport, WakeReleasesABlockedTake) {
  auto bus = DdsParticipant::Create(Options("wake"));
  auto reader = ReaderOn<msg::RoadSample>(bus.get());
  const auto start = std::chrono::steady_clock::now();
  std::thread waker([&] {
    std::this_thread::sleep_for(100ms);
    reader->Wake();
  });
  msg::RoadSample got;
  EXPECT_FALSE(reader->Take(&got, 10s));
  waker.join();
  // Released by the wake, long before the 10 s timeout (generous margin for a loaded machine).
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

TEST(Transport, ASamplesInfoNamesItsWriter) {
  auto a = DdsParticipant::Create(Options("w"));
  auto b = DdsParticipant::Create(Options("w"));
  auto c = DdsParticipant::Create(Options("w"));
  auto wa = WriterOn<msg::RoadSample>(a.get());
  auto wb = WriterOn<msg::RoadSample>(b.get());
  auto reader = ReaderOn<msg::RoadSample>(c.get());
  ASSERT_TRUE(wa->WaitForReaders(1, 5s) && wb->WaitForReaders(1, 5s));
  for (std::uint64_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(wa->Write(Sample(k, a->options().run_id)));
    ASSERT_TRUE(wb->Write(Sample(100 + k, a->options().run_id)));
  }
  std::set<std::uint64_t> of_a, of_b;
  for (int i = 0; i < 6; ++i) {
    msg::RoadSample got;
    runtime::SampleInfo info;
    ASSERT_TRUE(reader->Take(&got, 5s, &info)) << "sample " << i;
    (got.header().step() < 100 ? of_a : of_b).insert(info.writer);
  }
  // One hash per writer, and the two differ.
  ASSERT_EQ(of_a.size(), 1u);
  ASSERT_EQ(of_b.size(), 1u);
  EXPECT_NE(*of_a.begin(), *of_b.begin());
}

TEST(Transport, TheRealTimeProfileHasNoSharedMemory) {
  BusOptions o = Options("rt");
  o.participant_profile = "roadrig_realtime_participant";
  auto rt = DdsParticipant::Create(o);
  auto lockstep = DdsParticipant::Create(Options("rt"));
  const auto shm_transports = [](DdsParticipant* bus) {
    int n = 0;
    for (const auto& t : bus->participant()->get_qos().transport().user_transports) {
      n += std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) !=
           nullptr;
    }
    return n;
  };
  EXPECT_EQ(shm_transports(rt.get()), 0);
  EXPECT_EQ(shm_transports(lockstep.get()), 1);
  // A profile the file lacks: roadrig_participant.
  o.participant_profile = "no_such_profile";
  auto fallback = DdsParticipant::Create(o);
  EXPECT_EQ(shm_transports(fallback.get()), 1);
}

TEST(Control, CountsTheReadersOfATopicPerProcessNotPerRole) {
  // The plant and two drivers (a scripted one and a person who may take over), both reading the
  // state topic: the plant must wait for two state readers, not one.
  std::string error;
  runtime::DdsBus p(Options("c"));
  runtime::DdsBus d1(Options("c"));
  runtime::DdsBus d2(Options("c"));
  auto plant = node::Control::Create(&p, &p, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  auto a = node::Control::Create(&d1, &d1,
                                 {msg::kRoleDriver, "h", 10, 1000000, msg::kReadsState, false});
  auto b = node::Control::Create(&d2, &d2,
                                 {msg::kRoleDriver, "h", 10, 1000000, msg::kReadsState, false});
  a->Announce(msg::kCommandReady);
  b->Announce(msg::kCommandReady);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (plant->Readers(msg::kReadsState) < 2 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(plant->Pump(100ms, &error)) << error;
  }
  EXPECT_EQ(plant->Readers(msg::kReadsState), 2);
  EXPECT_EQ(plant->Readers(msg::kReadsProgress), 0);
  EXPECT_EQ(plant->Last(msg::kRoleDriver), msg::kCommandReady);
}

TEST(Control, AReaderOfSomeoneElseDoesNotStandInForAProcessThatSaidItReadsTheTopic) {
  // The monitor said (in its ready) that it reads the states; a reader of another program
  // matched the plant's state writer first. The plant waits for the monitor's reader, not for
  // a count of readers (with a count, the other program's reader would let it start early, and
  // the monitor would miss the first steps).
  std::string error;
  runtime::DdsBus p(Options("id"));
  runtime::DdsBus m(Options("id"));
  runtime::DdsBus other(Options("id"));
  auto plant = node::Control::Create(&p, &p, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  auto monitor =
      node::Control::Create(&m, &m, {msg::kRoleMonitor, "h", 10, 1000000, msg::kReadsState, false});
  runtime::Writer<msg::VehicleState> states(&p);
  runtime::Reader<msg::VehicleState> foreign(&other);
  ASSERT_TRUE(states.WaitForReaders(1, 10s));
  monitor->Announce(msg::kCommandReady);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (plant->Readers(msg::kReadsState) < 1 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(plant->Pump(100ms, &error)) << error;
  }
  const std::vector<std::uint64_t> readers = plant->ReaderParticipants(msg::kReadsState);
  ASSERT_EQ(readers.size(), 1u);
  EXPECT_EQ(states.matched(), 1);
  EXPECT_FALSE(states.WaitForReadersOf(readers, 1s));  // the foreign reader does not count
  runtime::Reader<msg::VehicleState> monitors(&m);
  EXPECT_TRUE(states.WaitForReadersOf(readers, 10s));
  EXPECT_EQ(states.matched(), 2);
}

TEST(Control, AFieldOfAPeerBeyondItsEnumIsNamedAndTheMessageIgnored) {
  // An enum field arrives as whatever 32 bits were sent. A driver's message of command 9 is no
  // command: not a ready (nor a later one, as a comparison of numbers would take it), so the
  // plant does not count the driver; the same writer's next message, a valid one, is read.
  std::ostringstream lines;
  log::Init("test", log::Level::kInfo, std::make_shared<spdlog::sinks::ostream_sink_mt>(lines));
  std::string error;
  runtime::DdsBus p(Options("enum"));
  runtime::DdsBus stranger(Options("enum"));
  auto plant = node::Control::Create(&p, &p, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  runtime::Writer<msg::RunControl> raw(&stranger);
  ASSERT_TRUE(raw.WaitForReaders(1, 10s));
  msg::RunControl m;
  m.header(msg::MakeHeader(p.run_id(), 0, 1000000, msg::kRoleDriver));
  m.command(static_cast<msg::Command>(9));
  m.parameter_hash_sha256({'h'});
  m.reads(msg::kReadsState);
  m.instance(7);
  ASSERT_TRUE(raw.Write(m));
  m.header(msg::MakeHeader(p.run_id(), 0, 1000000, msg::kRoleRoad));
  m.command(msg::kCommandReady);
  m.instance(8);
  ASSERT_TRUE(raw.Write(m));
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (plant->Last(msg::kRoleRoad) == msg::kCommandNone &&
         std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(plant->Pump(100ms, &error)) << error;
  }
  log::Flush();
  log::Init("roadrig", log::Level::kInfo);
  EXPECT_EQ(plant->Last(msg::kRoleRoad), msg::kCommandReady);
  EXPECT_EQ(plant->Last(msg::kRoleDriver), msg::kCommandNone);
  EXPECT_EQ(plant->Readers(msg::kReadsState), 1);  // the road's, not the driver's
  EXPECT_NE(lines.str().find("control topic: RunControl.command 9 is not a command: a message of "
                             "participant "),
            std::string::npos)
      << lines.str();
}

TEST(Control, OfTwoPlantsThatBothStartedTheLaterGivesWay) {
  // One run per run id when discovery was late (a busy machine): two plants started, neither
  // having heard the other. As soon as they hear each other, the one that started later refuses
  // itself, naming the other; the first goes on.
  std::string error;
  runtime::DdsBus p1(Options("two"));
  runtime::DdsBus p2(Options("two"));
  auto first = node::Control::Create(&p1, &p1, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  auto second = node::Control::Create(&p2, &p2, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  first->Announce(msg::kCommandReady);
  first->Announce(msg::kCommandStart);
  std::this_thread::sleep_for(5ms);  // a later start, to the clock's resolution
  second->Announce(msg::kCommandReady);
  second->Announce(msg::kCommandStart);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!second->refused() && std::chrono::steady_clock::now() < deadline) {
    second->Pump(100ms, &error);
  }
  ASSERT_TRUE(second->refused());
  EXPECT_NE(error.find(" is in use on domain "), std::string::npos) << error;
  for (int i = 0; i < 5; ++i) {
    std::string first_error;
    EXPECT_TRUE(first->Pump(100ms, &first_error)) << first_error;
  }
  EXPECT_FALSE(first->refused());
}

TEST(Control, AJoinerTakesThePlantsTopicsOnlyFromItsOwnPlant) {
  // Two plants on one run id (another launch's, before it is refused): the monitor of one
  // launch takes the states of its plant only, and drops the other's, counted.
  std::string error;
  runtime::DdsBus theirs(Options("own"));
  runtime::DdsBus ours(Options("own"));
  runtime::DdsBus joiner(Options("own"));
  node::NodeOptions ours_options;
  ours_options.session = 7;
  node::NodeOptions theirs_options;
  theirs_options.session = 8;
  auto their_plant =
      node::Control::Create(&theirs, &theirs, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  auto our_plant =
      node::Control::Create(&ours, &ours, {msg::kRolePlant, "h", 10, 1000000, 0, false});
  auto monitor = node::Control::Create(
      &joiner, &joiner, {msg::kRoleMonitor, "h", 10, 1000000, msg::kReadsState, false});
  their_plant->Apply(theirs_options);
  our_plant->Apply(ours_options);
  monitor->Apply(ours_options);
  runtime::Writer<msg::VehicleState> their_states(&theirs);
  runtime::Writer<msg::VehicleState> our_states(&ours);
  runtime::Reader<msg::VehicleState> states(&joiner);
  states.AcceptOnly([&](std::uint64_t p) { return monitor->binding().FromOurPlant(p); },
                    &joiner.clock());
  their_plant->Announce(msg::kCommandReady);
  our_plant->Announce(msg::kCommandReady);
  ASSERT_TRUE(their_states.WaitForReaders(1, 10s) && our_states.WaitForReaders(1, 10s));
  // Both plants heard: the joiner is bound to its launch's.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (monitor->binding().FromOurPlant(0) && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(monitor->Pump(100ms, &error)) << error;
  }
  for (std::uint64_t k = 0; k < 5; ++k) {
    msg::VehicleState s;
    s.header(msg::MakeHeader(theirs.run_id(), 100 + k, 1000000, msg::kRolePlant));
    ASSERT_TRUE(their_states.Write(s));
    s.header(msg::MakeHeader(ours.run_id(), k, 1000000, msg::kRolePlant));
    ASSERT_TRUE(our_states.Write(s));
  }
  std::vector<std::uint64_t> steps;
  msg::VehicleState got;
  while (steps.size() < 5 && states.Take(&got, 5s)) steps.push_back(got.header().step());
  EXPECT_EQ(steps, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  ASSERT_TRUE(their_states.Flush(5s));
  states.Hold();  // what is left there: the other plant's, dropped
  EXPECT_EQ(states.dropped(), 5u);
  EXPECT_FALSE(states.TryTake(&got));
}

TEST(Transport, BadOptionsAreRefused) {
  // The reason of the runtime::Error that Bus::Create throws for `o`.
  const auto refusal = [](const BusOptions& o) -> std::string {
    try {
      DdsParticipant::Create(o);
    } catch (const runtime::Error& e) {
      return e.what();
    }
    return "(not refused)";
  };
  BusOptions o = Options("bad");
  o.domain_id = 300;
  EXPECT_EQ(refusal(o), "domain id 300 is outside 0..232");
  o = Options("bad");
  o.qos_file = "/nonexistent/qos.xml";
  EXPECT_EQ(refusal(o), "cannot load the QoS profiles of /nonexistent/qos.xml");
  o = Options("bad");
  o.run_id = std::string(40, 'r');
  EXPECT_NE(refusal(o).find("must have 1 to 31 characters"), std::string::npos) << refusal(o);
  // Refused once the bus is half made (the QoS file loaded): what was made is deleted.
  o = Options("bad");
  o.peers = {"10.0.0.300"};
  EXPECT_EQ(refusal(o), "--peers: '10.0.0.300' is not an IPv4 address");
}

}  // namespace
}  // namespace roadrig::transport
