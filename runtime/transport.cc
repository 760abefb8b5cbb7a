#include "runtime/transport.h"

#include <arpa/inet.h>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutConsumer.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "runtime/log.h"

namespace roadrig::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string RunPartition(const std::string& run_id) { return "roadrig." + run_id; }

// The participants of the domain as discovery reports them (Fast DDS's threads), by GUID
// prefix: added when discovered, marked as left when removed or dropped (its lease ended).
class DiscoveryListener : public dds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(bool secured) : secured_(secured) {}
  void on_participant_discovery(
      dds::DomainParticipant* /*participant*/,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const auto& data = info.info;
    const Key key = KeyOf(data.m_guid.guidPrefix);
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
      const bool dropped = info.status == Status::DROPPED_PARTICIPANT;
      auto it = seen_.find(key);
      if (it == seen_.end() && dropped && secured_) {
        // With DDS Security discovery reports a participant once it is authenticated; one
        // dropped before is named too (the barrier's timeout says what it heard).
        it =
            seen_.emplace(key, runtime::ParticipantNamed(data.m_participantName.to_string())).first;
      }
      if (it == seen_.end()) return;
      it->second.left = true;
      it->second.lease_ended = dropped;
      if (dropped && secured_) {
        log::Warn(
            "{} was dropped: its participant's lease ended. With DDS Security, Fast DDS 2.9 "
            "authenticates it again only if it dropped this process too; should it not be heard "
            "again, start the processes of the run again (docs/security.md)",
            it->second.name);
      }
      return;
    }
    runtime::Participant p = runtime::ParticipantNamed(data.m_participantName.to_string());
    const auto& user = data.m_userData.data_vec();
    p.version.assign(user.begin(), std::find(user.begin(), user.end(), 0));
    for (const auto* list : {&data.metatraffic_locators.unicast, &data.default_locators.unicast}) {
      for (const auto& locator : *list) {
        if (locator.kind != LOCATOR_KIND_UDPv4) continue;
        const std::string a = eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator);
        if (p.address.empty()) p.address = a;
        if (std::find(p.addresses.begin(), p.addresses.end(), a) == p.addresses.end()) {
          p.addresses.push_back(a);
        }
      }
    }
    seen_[key] = std::move(p);
  }
  // DDS Security: a participant that failed authentication (another authority, an expired or
  // tampered certificate, or none where the governance wants one, when Fast DDS tells).
  void onParticipantAuthentication(
      dds::DomainParticipant* /*participant*/,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
    if (info.status != Info::UNAUTHORIZED_PARTICIPANT) return;
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    log::Warn(
        "a participant was refused: it failed authentication (GUID prefix {}; another "
        "authority's, an expired or a tampered certificate, or permissions that do not match)",
        guid.str());
    std::lock_guard<std::mutex> lock(mutex_);
    runtime::Participant p = runtime::ParticipantNamed("participant " + guid.str());
    p.refused = true;
    p.left = true;
    Key key = KeyOf(info.guid.guidPrefix);
    seen_[key] = std::move(p);
  }
  // Without `own` (the local participant, should discovery report it).
  std::vector<runtime::Participant> Seen(const eprosima::fastrtps::rtps::GuidPrefix_t& own) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<runtime::Participant> out;
    for (const auto& [key, p] : seen_) {
      if (key != KeyOf(own)) out.push_back(p);
    }
    return out;
  }

 private:
  using Key = std::array<unsigned char, 12>;
  static Key KeyOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
    Key key{};
    std::copy(std::begin(prefix.value), std::end(prefix.value), key.begin());
    return key;
  }
  mutable std::mutex mutex_;
  std::map<Key, runtime::Participant> seen_;
  const bool secured_;  // DDS Security (BusOptions::security)
};

void WriterMatches::on_publication_matched(
    eprosima::fastdds::dds::DataWriter* /*writer*/,
    const eprosima::fastdds::dds::PublicationMatchedStatus& info) {
  const std::uint64_t participant = detail::ParticipantHash(info.last_subscription_handle);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.current_count_change > 0) {
      participants_.insert(participant);
    } else if (info.current_count_change < 0) {
      const auto it = participants_.find(participant);
      if (it != participants_.end()) participants_.erase(it);
    }
  }
  changed_.notify_all();
}

bool WriterMatches::WaitUntil(const std::function<bool(const std::multiset<std::uint64_t>&)>& done,
                              std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_until(lock, deadline, [&] { return done(participants_); });
}

namespace {

// The UDP receive buffer asked for with --peers (and in deploy/qos/lab.xml); the kernel caps it
// at net.core.rmem_max (212992 on a default Debian: then 425984, twice that, is what a socket
// gets). With the default (212992) the monitor's socket overflows across hosts (thousands of
// drops a second, each resent), and a run across hosts goes at about half the steps/s of one
// host instead of 0.8 x (bench/lab_bench.sh, docs/performance.md).
constexpr std::uint32_t kReceiveBufferBytes = 4 << 20;

// True when UDP port `port` on any address can be bound now (nobody listens there).
bool UdpPortFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return free;
}

// A participant id whose unicast ports (RTPS port mapping: 7400 + 250 d + 10 + 2 p for
// discovery, + 11 + 2 p for data) are free, searched from a place that depends on this process's
// pid, avoiding ids whose shared-memory ports a killed process left behind. Fast DDS's own choice
// is the lowest free id, which after a SIGKILL is the dead process's: its shared-memory port
// (named by the same number) is left behind, and a peer that has it open keeps pushing into the
// dead one's queue, so a restarted monitor that takes the id is never heard. -1 (Fast DDS
// chooses) when none is free.
// Ids of this process's own participants (a test process may hold two), under the mutex that
// also covers their creation, so that two threads never pick the same one.
std::mutex g_ids_mutex;
std::set<int> g_ids;

// True when the shared-memory port files of RTPS port `port` exist: a process that exits
// normally removes them, one that was killed leaves them behind.
bool ShmPortLeftBehind(int port) {
  return std::filesystem::exists("/dev/shm/fastrtps_port" + std::to_string(port));
}

// Fast DDS's own log: its errors as by default (on stdout, in its format), and the warnings of its
// shared-memory transport about a port (one found not healthy, reset as a zombie, removed, made
// anew) into this process's log: a port made anew while a peer still holds the old one is one
// way that peer goes deaf to this process for good (docs/fast-dds.md, "Tests and faults"), and
// Fast DDS says so only as a warning. Its other warnings stay out, as by default (a buffer
// recycled while still queued, once in every run, costs a retransmission).
class FastDdsLog final : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    if (entry.kind == dds::Log::Kind::Error) {
      errors_.Consume(entry);
    } else if (entry.kind == dds::Log::Kind::Warning && entry.context.category != nullptr &&
               std::strcmp(entry.context.category, "RTPS_TRANSPORT_SHM") == 0 &&
               entry.message.find("Port") != std::string::npos) {
      log::Warn("Fast DDS shared-memory transport: {}", entry.message);
    }
  }

 private:
  dds::StdoutConsumer errors_;
};

void RouteFastDdsLog() {
  static std::once_flag once;
  std::call_once(once, [] {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<FastDdsLog>());
    dds::Log::SetVerbosity(dds::Log::Kind::Warning);
  });
}

int ParticipantIdFor(int domain_id) {
  constexpr int kIds = kParticipantIds;  // domain 232 leaves room for 62 below port 65535
  const int start = static_cast<int>(::getpid() % kIds);
  const int base = 7400 + 250 * domain_id;
  // First an id whose shared-memory ports a killed process did not leave behind; else any
  // whose UDP ports are free.
  for (const bool avoid_left_behind : {true, false}) {
    for (int i = 0; i < kIds; ++i) {
      const int id = (start + i) % kIds;
      const int meta = base + 10 + 2 * id;
      const int user = base + 11 + 2 * id;
      if (g_ids.count(id) != 0 || !UdpPortFree(meta) || !UdpPortFree(user)) continue;
      if (avoid_left_behind && (ShmPortLeftBehind(meta) || ShmPortLeftBehind(user))) continue;
      return id;
    }
  }
  return -1;
}

}  // namespace

std::unique_ptr<DdsParticipant> DdsParticipant::Create(const BusOptions& options) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw runtime::Error("domain id " + std::to_string(options.domain_id) + " is outside 0..232");
  }
  if (options.run_id.empty() || options.run_id.size() > 31) {
    throw runtime::Error("run id '" + options.run_id + "' must have 1 to 31 characters");
  }
  RouteFastDdsLog();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // The profiles first: the default file is loaded lazily, and reading QoS before that gives the
  // built-in defaults silently (docs/fast-dds.md).
  if (factory->load_XML_profiles_file(options.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw runtime::Error("cannot load the QoS profiles of " + options.qos_file);
  }
  std::unique_ptr<DdsParticipant> bus(new DdsParticipant(options));
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, pqos) !=
          ReturnCode_t::RETCODE_OK &&
      factory->get_participant_qos_from_profile("roadrig_participant", pqos) !=
          ReturnCode_t::RETCODE_OK) {
    throw runtime::Error(options.qos_file + ": no participant profile 'roadrig_participant'");
  }
  pqos.name(runtime::ParticipantName(
      options.participant_name.empty() ? "roadrig" : options.participant_name, options.run_id));
  const std::string version = std::string(runtime::kVersionPrefix) + ROADRIG_VERSION;
  pqos.user_data().data_vec(
      std::vector<eprosima::fastrtps::rtps::octet>(version.begin(), version.end()));
  bus->listener_ = std::make_unique<DiscoveryListener>(!options.security.dir.empty());
  if (!options.peers.empty() && !options.discovery_servers.empty()) {
    throw runtime::Error("--peers and --discovery-server exclude each other");
  }
  if (!options.peers.empty() || !options.discovery_servers.empty()) {
    // Unicast discovery to every participant id at every peer: a locator without a port is
    // announced only to ids below the transport's maxInitialPeersRange (4 by default), and the
    // ids here go up to 59 (docs/fast-dds.md).
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->maxInitialPeersRange = kParticipantIds;
    udp->receiveBufferSize = kReceiveBufferBytes;
    pqos.transport().user_transports.clear();
    pqos.transport().user_transports.push_back(udp);
    if (options.participant_profile != "roadrig_realtime_participant") {
      pqos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    pqos.transport().use_builtin_transports = false;
    auto& peers = pqos.wire_protocol().builtin.initialPeersList;
    peers.clear();
    for (const std::string& address : options.peers) {
      in_addr parsed{};
      if (::inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
        throw runtime::Error("--peers: '" + address + "' is not an IPv4 address");
      }
      eprosima::fastrtps::rtps::Locator_t locator;
      locator.kind = LOCATOR_KIND_UDPv4;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, address);
      peers.push_back(locator);
    }
    // Fast DDS's discovery server (e.g. `fastdds discovery -i N -l ADDR -p PORT`): the i-th
    // address is server id i, whose GUID prefix is the default one of that id. A super client
    // learns of every participant, so that a barrier timeout and roadrig doctor can still say
    // what was heard.
    auto& discovery = pqos.wire_protocol().builtin.discovery_config;
    for (std::size_t i = 0; i < options.discovery_servers.size(); ++i) {
      const std::string& server = options.discovery_servers[i];
      const std::size_t colon = server.rfind(':');
      in_addr parsed{};
      int port = 0;
      try {
        port = colon == std::string::npos ? 0 : std::stoi(server.substr(colon + 1));
      } catch (const std::exception&) {
        port = 0;
      }
      if (colon == std::string::npos ||
          ::inet_pton(AF_INET, server.substr(0, colon).c_str(), &parsed) != 1 || port <= 0 ||
          port > 65535) {
        throw runtime::Error("--discovery-server: '" + server + "' is not IPV4:PORT");
      }
      eprosima::fastdds::rtps::RemoteServerAttributes remote;
      eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(i),
                                                                    remote.guidPrefix);
      eprosima::fastrtps::rtps::Locator_t locator;
      locator.kind = LOCATOR_KIND_UDPv4;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, server.substr(0, colon));
      locator.port = static_cast<std::uint32_t>(port);
      remote.metatrafficUnicastLocatorList.push_back(locator);
      discovery.m_DiscoveryServers.push_back(remote);
      discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::SUPER_CLIENT;
    }
  }
  if (!options.security.dir.empty()) {
    // DDS Security's builtin plugins (runtime/security.h, docs/security.md).
    for (const auto& [name, value] : security::ParticipantProperties(options.security)) {
      pqos.properties().properties().emplace_back(name, value);
    }
    pqos.wire_protocol().builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(
        static_cast<std::int32_t>(security::kSecuredParticipantLease.count()), 0);
  }
  {
    std::lock_guard<std::mutex> lock(g_ids_mutex);
    pqos.wire_protocol().participant_id = ParticipantIdFor(options.domain_id);
    bus->participant_ = factory->create_participant(options.domain_id, pqos, bus->listener_.get(),
                                                    dds::StatusMask::none());
    if ((bus->participant_ == nullptr || !bus->participant_->is_enabled()) &&
        pqos.wire_protocol().participant_id >= 0) {
      // Taken meanwhile by another process: let Fast DDS choose.
      if (bus->participant_ != nullptr) factory->delete_participant(bus->participant_);
      pqos.wire_protocol().participant_id = -1;
      bus->participant_ = factory->create_participant(options.domain_id, pqos, bus->listener_.get(),
                                                      dds::StatusMask::none());
    }
    if (bus->participant_ != nullptr) {
      bus->participant_id_ = pqos.wire_protocol().participant_id;
      if (bus->participant_id_ >= 0) g_ids.insert(bus->participant_id_);
    }
  }
  if (bus->participant_ == nullptr) {
    std::string why = "cannot create a participant on domain " + std::to_string(options.domain_id);
    if (!options.security.dir.empty()) {
      why += " with the security of " + options.security.dir + "/" + options.security.name +
             " (Fast DDS refused it: its message above says why)";
    }
    throw runtime::Error(why);
  }
  dds::PublisherQos pub_qos = dds::PUBLISHER_QOS_DEFAULT;
  pub_qos.partition().push_back(RunPartition(options.run_id).c_str());
  bus->publisher_ = bus->participant_->create_publisher(pub_qos);
  dds::SubscriberQos sub_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  sub_qos.partition().push_back(RunPartition(options.run_id).c_str());
  bus->subscriber_ = bus->participant_->create_subscriber(sub_qos);
  if (bus->publisher_ == nullptr || bus->subscriber_ == nullptr) {
    throw runtime::Error("cannot create the publisher and subscriber of run " + options.run_id);
  }
  return bus;
}

std::string DescribeTransports(const BusOptions& options) {
  if (options.peers.empty() && options.discovery_servers.empty()) {
    return "transports and peers of " + options.qos_file;
  }
  std::string text = "transports UDPv4 on every interface";
  if (options.participant_profile != "roadrig_realtime_participant") text += " and shared memory";
  if (!options.discovery_servers.empty()) {
    text += "; discovery server";
    for (std::size_t i = 0; i < options.discovery_servers.size(); ++i) {
      text +=
          (i == 0 ? " " : ", ") + options.discovery_servers[i] + " (id " + std::to_string(i) + ")";
    }
    return text;
  }
  text += "; peers";
  for (std::size_t i = 0; i < options.peers.size(); ++i) {
    text += (i == 0 ? " " : ", ") + options.peers[i];
  }
  return text + " (participant ids 0-" + std::to_string(kParticipantIds - 1) + ")";
}

DdsParticipant::~DdsParticipant() {
  {
    std::lock_guard<std::mutex> lock(keep_mutex_);
    keep_stop_ = true;
  }
  keep_wake_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  std::lock_guard<std::mutex> lock(g_ids_mutex);
  g_ids.erase(participant_id_);
}

DdsParticipant::DdsParticipant(BusOptions options) : options_(std::move(options)) {}

std::vector<runtime::Participant> DdsParticipant::Participants() const {
  return listener_->Seen(participant_->guid().guidPrefix);
}

void DdsParticipant::KeepAlive(dds::DataWriter* writer, std::chrono::nanoseconds lease) {
  std::lock_guard<std::mutex> lock(keep_mutex_);
  kept_.push_back(writer);
  const std::chrono::nanoseconds period = lease / 4;
  if (keep_period_.count() == 0 || period < keep_period_) keep_period_ = period;
  if (!keeper_.joinable()) keeper_ = std::thread([this] { KeepLoop(); });
  keep_wake_.notify_all();
}

void DdsParticipant::Forget(dds::DataWriter* writer) {
  std::lock_guard<std::mutex> lock(keep_mutex_);
  std::erase(kept_, writer);
}

void DdsParticipant::KeepLoop() {
  int policy = SCHED_OTHER;
  sched_param param{};
  if (options_.keeper_fifo_priority > 0 &&
      pthread_getschedparam(pthread_self(), &policy, &param) == 0 && policy == SCHED_OTHER) {
    param.sched_priority = options_.keeper_fifo_priority;
    if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); e != 0) {
      log::Warn(
          "real time: the thread that asserts this process's liveliness stays at the normal "
          "scheduler (SCHED_FIFO {}: {}); on a busy machine its peers may take it for vanished "
          "for a moment (docs/realtime.md)",
          options_.keeper_fifo_priority, std::strerror(e));
    }
  }
  std::unique_lock<std::mutex> lock(keep_mutex_);
  while (!keep_stop_) {
    // Under the lock, so that Forget (before a writer is deleted) waits for this round.
    for (dds::DataWriter* w : kept_) w->assert_liveliness();
    keep_wake_.wait_for(lock, keep_period_, [this] { return keep_stop_; });
  }
}

dds::Topic* DdsParticipant::FindOrCreateTopic(const std::string& name, dds::TopicDataType* type) {
  dds::TypeSupport support(type);  // owns `type`
  if (participant_->find_type(support.get_type_name()).empty() &&
      support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw runtime::Error("cannot register type " + support.get_type_name());
  }
  if (auto* existing = dynamic_cast<dds::Topic*>(participant_->lookup_topicdescription(name))) {
    return existing;
  }
  dds::Topic* topic =
      participant_->create_topic(name, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw runtime::Error("cannot create topic " + name);
  return topic;
}

}  // namespace roadrig::transport
