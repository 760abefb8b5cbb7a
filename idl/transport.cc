#include "idl/transport.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace roadrig::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string RunPartition(const std::string& run_id) { return "roadrig." + run_id; }

std::unique_ptr<Bus> Bus::Create(const BusOptions& options, std::string* error) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    *error = "domain id " + std::to_string(options.domain_id) + " is outside 0..232";
    return nullptr;
  }
  if (options.run_id.empty() || options.run_id.size() > 31) {
    *error = "run id '" + options.run_id + "' must have 1 to 31 characters";
    return nullptr;
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // The profiles first: the default file is loaded lazily, and reading QoS before that gives the
  // built-in defaults silently (DDS_NOTES.md).
  if (factory->load_XML_profiles_file(options.qos_file) != ReturnCode_t::RETCODE_OK) {
    *error = "cannot load the QoS profiles of " + options.qos_file;
    return nullptr;
  }
  std::unique_ptr<Bus> bus(new Bus(options));
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile("roadrig_participant", pqos) !=
      ReturnCode_t::RETCODE_OK) {
    *error = options.qos_file + ": no participant profile 'roadrig_participant'";
    return nullptr;
  }
  pqos.name(options.participant_name.empty() ? "roadrig" : options.participant_name);
  bus->participant_ = factory->create_participant(options.domain_id, pqos);
  if (bus->participant_ == nullptr) {
    *error = "cannot create a participant on domain " + std::to_string(options.domain_id);
    return nullptr;
  }
  dds::PublisherQos pub_qos = dds::PUBLISHER_QOS_DEFAULT;
  pub_qos.partition().push_back(RunPartition(options.run_id).c_str());
  bus->publisher_ = bus->participant_->create_publisher(pub_qos);
  dds::SubscriberQos sub_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  sub_qos.partition().push_back(RunPartition(options.run_id).c_str());
  bus->subscriber_ = bus->participant_->create_subscriber(sub_qos);
  if (bus->publisher_ == nullptr || bus->subscriber_ == nullptr) {
    *error = "cannot create the publisher and subscriber of run " + options.run_id;
    return nullptr;
  }
  return bus;
}

Bus::~Bus() {
  {
    std::lock_guard<std::mutex> lock(keep_mutex_);
    keep_stop_ = true;
  }
  keep_wake_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void Bus::KeepAlive(dds::DataWriter* writer, std::chrono::nanoseconds lease) {
  std::lock_guard<std::mutex> lock(keep_mutex_);
  kept_.push_back(writer);
  const std::chrono::nanoseconds period = lease / 4;
  if (keep_period_.count() == 0 || period < keep_period_) keep_period_ = period;
  if (!keeper_.joinable()) keeper_ = std::thread([this] { KeepLoop(); });
  keep_wake_.notify_all();
}

void Bus::Forget(dds::DataWriter* writer) {
  std::lock_guard<std::mutex> lock(keep_mutex_);
  std::erase(kept_, writer);
}

void Bus::KeepLoop() {
  std::unique_lock<std::mutex> lock(keep_mutex_);
  while (!keep_stop_) {
    // Under the lock, so that Forget (before a writer is deleted) waits for this round.
    for (dds::DataWriter* w : kept_) w->assert_liveliness();
    keep_wake_.wait_for(lock, keep_period_, [this] { return keep_stop_; });
  }
}

dds::Topic* Bus::FindOrCreateTopic(const std::string& name, dds::TopicDataType* type,
                                   std::string* error) {
  dds::TypeSupport support(type);  // owns `type`
  if (participant_->find_type(support.get_type_name()).empty() &&
      support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    *error = "cannot register type " + support.get_type_name();
    return nullptr;
  }
  if (auto* existing = dynamic_cast<dds::Topic*>(participant_->lookup_topicdescription(name))) {
    return existing;
  }
  dds::Topic* topic =
      participant_->create_topic(name, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) *error = "cannot create topic " + name;
  return topic;
}

}  // namespace roadrig::transport
