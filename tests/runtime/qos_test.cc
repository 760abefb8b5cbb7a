// The QoS profiles of deploy/qos load and say what the runtime relies on. Each test runs in its
// own process (gtest_discover_tests), so the two files, which use the same profile names, never
// meet in one profile manager.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <memory>
#include <string>

#include "runtime/node_common.h"
#include "tests/support/test_support.h"

namespace roadrig {
namespace {

using eprosima::fastdds::dds::DataReaderQos;
using eprosima::fastdds::dds::DataWriterQos;
using eprosima::fastdds::dds::DomainParticipant;
using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;
using eprosima::fastrtps::types::ReturnCode_t;

// A participant's lease as the file says it, in ns; and its announcement period.
std::int64_t LeaseNs(const DomainParticipantQos& q) {
  const auto& d = q.wire_protocol().builtin.discovery_config;
  return std::int64_t{d.leaseDuration.seconds} * 1000000000 + d.leaseDuration.nanosec;
}
std::int64_t AnnouncementNs(const DomainParticipantQos& q) {
  const auto& d = q.wire_protocol().builtin.discovery_config;
  return std::int64_t{d.leaseDuration_announcementperiod.seconds} * 1000000000 +
         d.leaseDuration_announcementperiod.nanosec;
}

// The lease that lockstep's vanish rule relies on (node::kParticipantLease), announced four
// times within it.
void ExpectProjectLease(const DomainParticipantQos& q) {
  const std::int64_t lease =
      std::chrono::duration_cast<std::chrono::nanoseconds>(node::kParticipantLease).count();
  EXPECT_EQ(LeaseNs(q), lease);
  EXPECT_EQ(AnnouncementNs(q), lease / 4);
}

void CheckProfileFile(const std::string& name) {
  ::setenv("SKIP_DEFAULT_XML", "1",
           1);  // no stray DEFAULT_FASTRTPS_PROFILES.xml (docs/fast-dds.md)
  auto* factory = DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(testing::SourcePath("deploy/qos/" + name)),
            ReturnCode_t::RETCODE_OK);
  DomainParticipantQos pqos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("roadrig_participant", pqos),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(pqos.transport().use_builtin_transports);
  ExpectProjectLease(pqos);
  // Real time: no shared memory (a SIGKILLed peer can leave its port locked); a file without the
  // profile (lab.xml, UDP only anyway) falls back to roadrig_participant.
  DomainParticipantQos rt;
  if (factory->get_participant_qos_from_profile("roadrig_realtime_participant", rt) ==
      ReturnCode_t::RETCODE_OK) {
    ASSERT_FALSE(rt.transport().user_transports.empty());
    for (const auto& t : rt.transport().user_transports) {
      EXPECT_EQ(std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t),
                nullptr);
      EXPECT_NE(std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t),
                nullptr);
    }
    EXPECT_FALSE(rt.transport().use_builtin_transports);
    ExpectProjectLease(rt);
  } else {
    EXPECT_EQ(name, "lab.xml");
  }
  int shm = 0;
  for (const auto& t : pqos.transport().user_transports) {
    shm += std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) !=
           nullptr;
  }
  EXPECT_EQ(shm, name == "local.xml" ? 1 : 0);  // lockstep on one machine: shared memory (+ UDP)
  // A participant of its own (domain from the pid, as Fast DDS's tests do) to read the endpoint
  // profiles through.
  const int domain = 100 + static_cast<int>(::getpid() % 100);
  DomainParticipant* p = factory->create_participant_with_profile(domain, "roadrig_participant");
  ASSERT_NE(p, nullptr);
  auto* pub = p->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  auto* sub = p->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  DataWriterQos w;
  ASSERT_EQ(pub->get_datawriter_qos_from_profile("roadrig_lockstep_writer", w),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(w.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.liveliness().lease_duration.nanosec, 200000000u);
  // AUTOMATIC keeps a killed peer alive for the participant lease (deploy/qos/local.xml).
  EXPECT_EQ(w.liveliness().kind, eprosima::fastdds::dds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod.nanosec, 10000000u);
  // max_samples >= max_instances * max_samples_per_instance (docs/fast-dds.md).
  EXPECT_GE(w.resource_limits().max_samples,
            w.resource_limits().max_instances * w.resource_limits().max_samples_per_instance);
  // The last words of a process (the plant's end) are repaired within its short flush.
  DataWriterQos c;
  ASSERT_EQ(pub->get_datawriter_qos_from_profile("roadrig_control_writer", c),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(c.reliable_writer_qos().times.heartbeatPeriod.seconds, 0);
  EXPECT_EQ(c.reliable_writer_qos().times.heartbeatPeriod.nanosec, 50000000u);
  DataReaderQos r;
  ASSERT_EQ(sub->get_datareader_qos_from_profile("roadrig_control_reader", r),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(r.history().depth, 32);
  p->delete_contained_entities();
  factory->delete_participant(p);
}

TEST(QosProfiles, LocalLoads) { CheckProfileFile("local.xml"); }
TEST(QosProfiles, LabLoads) { CheckProfileFile("lab.xml"); }

}  // namespace
}  // namespace roadrig
