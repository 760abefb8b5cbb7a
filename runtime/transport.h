#pragma once
// The DDS edge shared by every node: one participant per process from the project's QoS file,
// the run id as a DDS partition (runs on one domain neither see nor slow each other), topic
// names behind one prefix, and typed writers and readers that block on WaitSets, never spin.
// Lifecycle of docs/architecture.md: Create (configure: every entity made here, throwing
// runtime::Error that names what failed), use, and the destructor deletes what was made.

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "idl/roadrigPubSubTypes.h"
#include "runtime/bus.h"
#include "runtime/process_context.h"
#include "runtime/security.h"

namespace roadrig::transport {

/// The DDS type support of a message type (fastddsgen's PubSubType).
template <class T>
struct PubSubTypeOf;
#define ROADRIG_PUBSUB_TYPE(Type)       \
  template <>                           \
  struct PubSubTypeOf<msg::Type> {      \
    using type = msg::Type##PubSubType; \
  };
ROADRIG_PUBSUB_TYPE(RoadSample)
ROADRIG_PUBSUB_TYPE(DriverCommand)
ROADRIG_PUBSUB_TYPE(VehicleState)
ROADRIG_PUBSUB_TYPE(Progress)
ROADRIG_PUBSUB_TYPE(RunControl)
ROADRIG_PUBSUB_TYPE(RunMetrics)
ROADRIG_PUBSUB_TYPE(PlantReport)
ROADRIG_PUBSUB_TYPE(ProcessStatus)
ROADRIG_PUBSUB_TYPE(DoctorProbe)
#undef ROADRIG_PUBSUB_TYPE

/// Where a topic lives: its name under the prefix and the QoS profiles of its endpoints, those
/// of the run's topics from their one table (runtime/topics.h).
template <class T>
struct TopicTraits {
  using PubSubType = typename PubSubTypeOf<T>::type;
  static constexpr const runtime::TopicSpec& kSpec = runtime::SpecOf(runtime::TopicOf<T>::kId);
  static constexpr const char* kName = kSpec.name;
  static constexpr const char* kWriterProfile = kSpec.writer_profile;
  static constexpr const char* kReaderProfile = kSpec.reader_profile;
};
/// `roadrig doctor`'s probe: not a topic of a run, with the control topic's profiles.
template <>
struct TopicTraits<msg::DoctorProbe> {
  using PubSubType = msg::DoctorProbePubSubType;
  static constexpr const char* kName = "doctor";
  static constexpr const char* kWriterProfile = "roadrig_control_writer";
  static constexpr const char* kReaderProfile = "roadrig_control_reader";
};

/// The keeper's SCHED_FIFO priority in real time (BusOptions::keeper_fifo_priority): the lowest,
/// above every thread of the normal scheduler and below everything of real time (the plant's
/// loop, the kernel's threaded interrupts). It works for microseconds every lease / 4.
inline constexpr int kKeeperFifoPriority = 1;

/// How a process joins the bus.
struct BusOptions {
  int domain_id = 0;   ///< 0 to 232
  std::string run_id;  ///< the partition; at most 31 characters
  std::string topic_prefix = "roadrig";
  std::string qos_file;          ///< deploy/qos/local.xml or lab.xml
  std::string participant_name;  ///< shown to discovery tools
  /// Real-time mode: the liveliness lease offered by this process's manual-by-topic writers in
  /// place of the profile's (0: the profile's), and writers that never block on a reader (the
  /// lockstep profiles' KEEP_ALL becomes KEEP_LAST of the same depth: a slow or dead reader
  /// loses samples, which it records as gaps, instead of holding the plant's clock).
  std::chrono::nanoseconds liveliness_lease{0};
  bool never_block = false;
  /// Real time: the SCHED_FIFO priority of the thread that asserts the writers' liveliness
  /// (KeepAlive) when the process itself runs at the normal scheduler (0: as the process). With
  /// a 100 ms lease, a road or monitor starved by a busy machine is taken for vanished and back
  /// (kKeeperFifoPriority).
  int keeper_fifo_priority = 0;
  /// The participant profile of the QoS file; a file without it uses "roadrig_participant".
  std::string participant_profile = "roadrig_participant";
  /// Unicast discovery (--peers): the IPv4 addresses of the rig's hosts. Non-empty: the transports
  /// become UDPv4 on every interface (plus shared memory, but in real time) announcing to every
  /// participant id the project uses (kParticipantIds) at each address, in place of the
  /// profile's transports and initial peers.
  std::vector<std::string> peers{};
  /// --discovery-server: Fast DDS discovery servers, "IPV4:PORT", the i-th of server id i (the
  /// same transports as with peers; excludes peers).
  std::vector<std::string> discovery_servers{};
  /// --security: the identity this participant authenticates as (security::Check resolved it);
  /// an empty dir: no DDS Security.
  security::Identity security{};
};

/// Participant ids the processes take (from their pid, runtime/transport.cc): 0 to 59 per domain.
inline constexpr int kParticipantIds = 60;

/// What the bus of `options` uses, for the first line of a process's log: "transports UDPv4 on
/// every interface and shared memory; peers 10.0.0.2, 10.0.0.3 (participant ids 0-59)", or the
/// QoS file's when no peers are given.
std::string DescribeTransports(const BusOptions& options);

/// The partition of a run.
std::string RunPartition(const std::string& run_id);

class DiscoveryListener;

/// The readers a writer has matched, by participant (its match listener: Fast DDS 2.9 does not
/// implement DataWriter::get_matched_subscriptions), for DdsWriter::WaitForReaders(Of).
class WriterMatches final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  /// Until `done(participants of the matched readers, one entry per reader)`, or `deadline`.
  bool WaitUntil(const std::function<bool(const std::multiset<std::uint64_t>&)>& done,
                 std::chrono::steady_clock::time_point deadline);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::multiset<std::uint64_t> participants_;
};

/// One process's participant, publisher and subscriber in the partition of its run.
class DdsParticipant {
 public:
  /// Loads the QoS file, creates the participant and the partitioned publisher and subscriber;
  /// never null. Throws runtime::Error naming what failed (an option, the QoS file, the
  /// participant).
  static std::unique_ptr<DdsParticipant> Create(const BusOptions& options);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  const BusOptions& options() const { return options_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  /// The topic of T, registered once; never null. Throws runtime::Error naming the type or topic.
  template <class T>
  eprosima::fastdds::dds::Topic* TopicOf();

  /// Asserts the liveliness of `writer` (MANUAL_BY_TOPIC) every quarter of `lease` from the
  /// bus's keeper thread until Forget, so that a process blocked on its peers stays alive and
  /// one that dies or hangs is reported within the lease. The thread sleeps on a condition
  /// variable between rounds.
  void KeepAlive(eprosima::fastdds::dds::DataWriter* writer, std::chrono::nanoseconds lease);
  void Forget(eprosima::fastdds::dds::DataWriter* writer);
  /// The other participants discovered on the domain and not gone (any run, any program).
  std::vector<runtime::Participant> Participants() const;

 private:
  explicit DdsParticipant(BusOptions options);
  void KeepLoop();
  eprosima::fastdds::dds::Topic* FindOrCreateTopic(const std::string& name,
                                                   eprosima::fastdds::dds::TopicDataType* type);
  BusOptions options_;
  std::unique_ptr<DiscoveryListener> listener_;  // outlives the participant
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  int participant_id_ = -1;  // chosen by ParticipantIdFor (transport.cc), -1: by Fast DDS
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex keep_mutex_;
  std::condition_variable keep_wake_;
  std::vector<eprosima::fastdds::dds::DataWriter*> kept_;
  std::chrono::nanoseconds keep_period_{0};
  bool keep_stop_ = false;
  std::thread keeper_;
};

/// The writer of T on its topic: the Fast DDS implementation of runtime::UntypedWriter (typed by
/// runtime::Writer<T>).
template <class T>
class DdsWriter final : public runtime::UntypedWriter {
 public:
  /// `ownership_strength`: for a topic of exclusive ownership (the driver's), this writer's
  /// strength; ignored otherwise. Never null; throws runtime::Error naming the topic and profile
  /// (and, with DDS Security, the identity whose permissions refuse it).
  static std::unique_ptr<DdsWriter> Create(DdsParticipant* participant,
                                           std::uint32_t ownership_strength = 0);
  ~DdsWriter() override;
  /// Publishes a T; with the lockstep profile a full reader blocks this call (back-pressure).
  bool Write(const void* sample) override;
  /// Readers matched right now.
  int matched() const override;
  /// Blocks (on a condition variable the match listener signals, no polling) until at least
  /// `count` readers are matched, or `timeout`.
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout) override;
  /// The same until a reader of each participant in `participants` is matched (a hash of the
  /// participant's GUID prefix, as runtime::SampleInfo::participant gives a writer's).
  bool WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                        std::chrono::nanoseconds timeout) override;
  /// Waits until every matched reader acknowledged what was written (the flush before exit).
  bool Flush(std::chrono::nanoseconds timeout) override;

 private:
  DdsWriter() = default;
  DdsParticipant* participant_ = nullptr;
  std::unique_ptr<WriterMatches> matches_;  // outlives writer_ (deleted in ~DdsWriter)
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// The reader of T on its topic, with a WaitSet on data arrival and a guard condition to wake it:
/// the Fast DDS implementation of runtime::UntypedReader (typed by runtime::Reader<T>).
template <class T>
class DdsReader final : public runtime::UntypedReader {
 public:
  /// Never null; throws runtime::Error as DdsWriter::Create does.
  static std::unique_ptr<DdsReader> Create(DdsParticipant* participant);
  ~DdsReader() override;
  /// Takes the next T, blocking up to `timeout` (zero: never) until one is there or Wake(); with
  /// its publish-to-receive latency (the writer's source timestamp to this reader's reception
  /// timestamp: both host clocks, so across machines only as good as their synchronization), and
  /// hashes of its writer and its writer's participant.
  bool Take(void* sample, std::chrono::nanoseconds timeout, runtime::SampleInfo* info) override;
  /// Takes every sample there (at most `max`) in one call, on loan: much cheaper than one take
  /// per sample when many are queued (a recorder that catches up). Never blocks.
  int TakeAll(Each each, void* context, int max) override;
  /// Wakes a thread blocked in Take (from a signal-watching thread, say).
  void Wake() override;
  int matched() const override;
  /// Writers alive right now (liveliness) and still matched.
  int alive_writers() const override;

 private:
  DdsReader() = default;
  bool TakeNext(T* sample, runtime::SampleInfo* info);
  DdsParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::GuardCondition wake_;
};

}  // namespace roadrig::transport

#include "runtime/transport_impl.h"
