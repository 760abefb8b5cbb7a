// An example of a driver process written on Fast DDS from the contract of docs/protocol.md
// ("Writing your own driver process") and the installed roadrig package alone: the topic types
// of roadrig::types and the QoS profiles of its local.xml. It takes the driver's role of a
// lockstep run of a closed-loop scenario and steers the car to a lateral offset of kTargetY m
// with a proportional law on the lateral position and the yaw angle.
//
//   fastdds_driver DOMAIN RUN_ID PARAMETER_HASH EXCHANGE_STEPS EXCHANGE_STEP_NS [LOG]
//
// PARAMETER_HASH, EXCHANGE_STEPS and EXCHANGE_STEP_NS are what `roadrig describe SCENARIO --json`
// says. LOG (optional) receives "k delta_rad" with %.17g for every command sent, so that a test
// can compare it with the plant's inputs.csv. Exit 0 when the plant ended the run, 1 on a
// failure, 2 on bad usage.

#include <roadrig/idl/roadrig.h>
#include <roadrig/idl/roadrigPubSubTypes.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <random>
#include <string>

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
namespace msg = roadrig::msg;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint32_t kStrength = 10;
constexpr double kTargetY = 1.0;  // m, to the left
constexpr double kGainY = 0.02;   // rad per m of lateral error
constexpr double kGainPsi = 0.5;  // rad per rad of yaw

struct Run {
  std::string run_id;
  std::int64_t step_ns = 0;
  std::uint64_t steps = 0;
  FILE* log = nullptr;
};

msg::CommonHeader Header(const Run& run, std::uint64_t k) {
  msg::CommonHeader h;
  std::array<char, 32> id{};
  std::snprintf(id.data(), id.size(), "%s", run.run_id.c_str());
  h.run_id(id);
  h.step(k);
  h.sim_time_ns(static_cast<std::int64_t>(k) * run.step_ns);
  h.source_id(msg::kRoleDriver);
  return h;
}

// The law: steer towards Y = kTargetY, straightening the yaw (state: X last, Y first, psi 5th).
double Law(const msg::VehicleState& s) {
  const double y = s.state()[0], psi = s.state()[4];
  return std::clamp(kGainY * (kTargetY - y) - kGainPsi * psi, -0.1, 0.1);
}
double LawAtRest() { return std::clamp(kGainY * kTargetY, -0.1, 0.1); }

bool Send(const Run& run, fdds::DataWriter* writer, std::uint64_t k, double delta) {
  msg::DriverCommand c;
  c.header(Header(run, k));
  c.delta_rad(delta);
  c.ownership_strength(kStrength);
  if (run.log != nullptr) std::fprintf(run.log, "%" PRIu64 " %.17g\n", k, delta);
  return writer->write(&c);
}

int Fail(const char* what) {
  std::fprintf(stderr, "fastdds_driver: %s\n", what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr,
                 "usage: fastdds_driver DOMAIN RUN_ID PARAMETER_HASH EXCHANGE_STEPS "
                 "EXCHANGE_STEP_NS [LOG]\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  Run run;
  run.run_id = argv[2];
  const std::string hash = argv[3];
  run.steps = std::strtoull(argv[4], nullptr, 10);
  run.step_ns = std::strtoll(argv[5], nullptr, 10);
  run.log = argc > 6 ? std::fopen(argv[6], "w") : nullptr;
  if (hash.size() != 64 || run.run_id.size() > 31 || run.steps == 0 || run.step_ns <= 0) {
    std::fprintf(stderr, "fastdds_driver: a bad hash, run id, N or h_x\n");
    return 2;
  }
  std::random_device random;
  const std::uint64_t instance = ((static_cast<std::uint64_t>(random()) << 32) | random()) | 1u;

  // The participant, the endpoints and their QoS: the profiles of roadrig's local.xml.
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(ROADRIG_QOS_FILE) != ReturnCode_t::RETCODE_OK) {
    return Fail("cannot load the QoS profiles of " ROADRIG_QOS_FILE);
  }
  fdds::DomainParticipant* participant =
      factory->create_participant_with_profile(domain, "roadrig_participant");
  if (participant == nullptr) return Fail("no participant");
  fdds::PublisherQos pub_qos;
  fdds::SubscriberQos sub_qos;
  const std::string partition = "roadrig." + run.run_id;
  pub_qos.partition().push_back(partition.c_str());
  sub_qos.partition().push_back(partition.c_str());
  fdds::Publisher* publisher = participant->create_publisher(pub_qos);
  fdds::Subscriber* subscriber = participant->create_subscriber(sub_qos);
  fdds::TypeSupport state_type(new msg::VehicleStatePubSubType());
  fdds::TypeSupport driver_type(new msg::DriverCommandPubSubType());
  fdds::TypeSupport control_type(new msg::RunControlPubSubType());
  state_type.register_type(participant);
  driver_type.register_type(participant);
  control_type.register_type(participant);
  fdds::Topic* t_state = participant->create_topic("roadrig/state", state_type.get_type_name(),
                                                   fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* t_driver = participant->create_topic("roadrig/driver", driver_type.get_type_name(),
                                                    fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* t_control = participant->create_topic(
      "roadrig/control", control_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataWriterQos wq;
  publisher->get_datawriter_qos_from_profile("roadrig_driver_writer", wq);
  wq.ownership_strength().value = kStrength;
  fdds::DataWriter* commands = publisher->create_datawriter(t_driver, wq);
  fdds::DataReader* states =
      subscriber->create_datareader_with_profile(t_state, "roadrig_lockstep_reader");
  fdds::DataWriter* control_out =
      publisher->create_datawriter_with_profile(t_control, "roadrig_control_writer");
  fdds::DataReader* control_in =
      subscriber->create_datareader_with_profile(t_control, "roadrig_control_reader");
  if (commands == nullptr || states == nullptr || control_out == nullptr || control_in == nullptr) {
    return Fail("cannot create the endpoints");
  }

  // Ready, repeated every 250 ms until the plant starts the run with this instance admitted.
  msg::RunControl ready;
  ready.header(Header(run, 0));
  ready.command(msg::kCommandReady);
  std::array<char, 65> h{};
  std::snprintf(h.data(), h.size(), "%s", hash.c_str());
  ready.parameter_hash_sha256(h);
  ready.exchange_steps(run.steps);
  ready.exchange_step_ns(run.step_ns);
  ready.reads(msg::kReadsState);
  ready.clock(msg::kClockLockstep);
  ready.instance(instance);
  std::array<char, 64> host{};
  ::gethostname(host.data(), host.size() - 1);
  ready.host(host);
  ready.pid(static_cast<std::uint32_t>(::getpid()));
  ready.since_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                     std::chrono::system_clock::now().time_since_epoch())
                     .count());
  // What it is (protocol 3): the plant's record of who steered names it.
  const auto text = [](const char* v) {
    std::array<char, 32> out{};
    std::snprintf(out.data(), out.size(), "%s", v);
    return out;
  };
  ready.name(text("fastdds_driver"));
  ready.vendor(text("roadrig examples"));
  ready.version(text("1"));
  ready.inputs_source(msg::kSourceExternal);

  // Woken by the control topic and the states: a WaitSet, never a spin.
  fdds::WaitSet waitset;
  control_in->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  states->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset.attach_condition(control_in->get_statuscondition());
  waitset.attach_condition(states->get_statuscondition());

  bool started = false;
  msg::Command ended = msg::kCommandNone;
  std::uint64_t answered = 0;  // commands 0 .. answered - 1 sent
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  auto last_ready = Clock::now() - std::chrono::seconds(1);
  auto last_write = Clock::now();
  fdds::ConditionSeq active;
  while (ended == msg::kCommandNone) {
    if (!started && Clock::now() - last_ready >= std::chrono::milliseconds(250)) {
      control_out->write(&ready);
      last_ready = Clock::now();
    }
    waitset.wait(active, eprosima::fastrtps::Duration_t(0, 50'000'000));
    msg::RunControl c;
    fdds::SampleInfo info;
    while (control_in->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || c.header().source_id() != msg::kRolePlant) continue;
      if (c.command() == msg::kCommandStart && !started) {
        const auto& admitted = c.admitted();
        started = std::find(admitted.begin(), admitted.end(), instance) != admitted.end();
        if (!started) return Fail("the plant started without this driver");
        // The commands of steps 0 and 1, for x_0, before any state comes.
        Send(run, commands, 0, LawAtRest());
        Send(run, commands, 1, LawAtRest());
        answered = 2;
        last_write = Clock::now();
      }
      if (c.command() == msg::kCommandEnd || c.command() == msg::kCommandAbort) ended = c.command();
    }
    msg::VehicleState s;
    while (states->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      // Before the start a state is not ours to answer (another run's): dropped.
      if (!started || !info.valid_data) continue;
      // The state of step k is answered with the command of step k + 1 (none for state N).
      const std::uint64_t next = s.header().step() + 1;
      if (next < answered || next > run.steps) continue;
      if (!Send(run, commands, next, Law(s))) return Fail("cannot write a command");
      answered = next + 1;
      last_write = Clock::now();
    }
    if (!started && Clock::now() > give_up) return Fail("no start of the plant within 30 s");
    // MANUAL_BY_TOPIC liveliness: asserted at least every 50 ms while no command goes.
    if (Clock::now() - last_write > std::chrono::milliseconds(50)) {
      commands->assert_liveliness();
      last_write = Clock::now();
    }
  }
  if (run.log != nullptr) std::fclose(run.log);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  std::printf("fastdds_driver: %s after %" PRIu64 " commands\n",
              ended == msg::kCommandEnd ? "the plant ended the run" : "the plant aborted the run",
              answered);
  return ended == msg::kCommandEnd ? 0 : 1;
}
