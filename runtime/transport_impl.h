#pragma once
// Template definitions of runtime/transport.h.

#include <algorithm>
#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>

namespace roadrig::transport {

// A Duration_t from a std::chrono duration.
inline eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds d) {
  const auto ns = d.count() < 0 ? 0 : d.count();
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                                        static_cast<uint32_t>(ns % 1000000000));
}

template <class T>
eprosima::fastdds::dds::Topic* DdsParticipant::TopicOf() {
  using Traits = TopicTraits<T>;
  return FindOrCreateTopic(options_.topic_prefix + "/" + Traits::kName,
                           new typename Traits::PubSubType());
}

namespace detail {
/// Why an endpoint of `topic` could not be created: `what` ("cannot create the writer of
/// roadrig/state (profile ...)"), and under DDS Security first the identity whose permissions do
/// not allow `action` ("writing", "reading") on it, the likely cause.
inline std::string EndpointRefused(const DdsParticipant& bus, const std::string& what,
                                   const char* action, const std::string& topic) {
  const BusOptions& o = bus.options();
  if (o.security.dir.empty()) return what;
  return "the permissions of identity '" + o.security.name + "' (" + o.security.dir + "/" +
         o.security.name + "/permissions.xml) do not allow " + action + " " + topic +
         " in partition " + RunPartition(o.run_id) + ": " + what;
}
}  // namespace detail

template <class T>
std::unique_ptr<DdsWriter<T>> DdsWriter<T>::Create(DdsParticipant* bus,
                                                   std::uint32_t ownership_strength) {
  namespace dds = eprosima::fastdds::dds;
  dds::Topic* topic = bus->TopicOf<T>();
  dds::DataWriterQos qos;
  if (bus->publisher()->get_datawriter_qos_from_profile(TopicTraits<T>::kWriterProfile, qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw runtime::Error(bus->options().qos_file + ": no data_writer profile '" +
                         TopicTraits<T>::kWriterProfile + "'");
  }
  if (qos.ownership().kind == dds::EXCLUSIVE_OWNERSHIP_QOS) {
    qos.ownership_strength().value = ownership_strength;
  }
  const bool manual = qos.liveliness().kind == dds::MANUAL_BY_TOPIC_LIVELINESS_QOS &&
                      qos.liveliness().lease_duration != eprosima::fastrtps::c_TimeInfinite;
  if (manual && bus->options().liveliness_lease.count() > 0) {
    qos.liveliness().lease_duration = ToDuration(bus->options().liveliness_lease);
  }
  if (bus->options().never_block && qos.history().kind == dds::KEEP_ALL_HISTORY_QOS) {
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = qos.resource_limits().max_samples_per_instance;
  }
  std::unique_ptr<DdsWriter> w(new DdsWriter());
  w->participant_ = bus;
  w->matches_ = std::make_unique<WriterMatches>();
  w->writer_ = bus->publisher()->create_datawriter(topic, qos, w->matches_.get(),
                                                   dds::StatusMask::publication_matched());
  if (w->writer_ == nullptr) {
    throw runtime::Error(detail::EndpointRefused(*bus,
                                                 "cannot create the writer of " +
                                                     topic->get_name() + " (profile " +
                                                     TopicTraits<T>::kWriterProfile + ")",
                                                 "writing", topic->get_name()));
  }
  if (manual) {
    const auto& lease = w->writer_->get_qos().liveliness().lease_duration;
    bus->KeepAlive(w->writer_,
                   std::chrono::seconds(lease.seconds) + std::chrono::nanoseconds(lease.nanosec));
  }
  return w;
}

template <class T>
DdsWriter<T>::~DdsWriter() {
  if (writer_ == nullptr) return;
  participant_->Forget(writer_);
  participant_->publisher()->delete_datawriter(writer_);
}

template <class T>
bool DdsWriter<T>::Write(const void* sample) {
  T copy = *static_cast<const T*>(sample);  // the DDS API takes a non-const pointer
  return writer_->write(&copy);
}

template <class T>
int DdsWriter<T>::matched() const {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

template <class T>
bool DdsWriter<T>::WaitForReaders(int count, std::chrono::nanoseconds timeout) {
  const std::size_t n = count < 0 ? 0 : static_cast<std::size_t>(count);
  return matches_->WaitUntil([n](const std::multiset<std::uint64_t>& p) { return p.size() >= n; },
                             std::chrono::steady_clock::now() + timeout);
}

template <class T>
bool DdsWriter<T>::WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                                    std::chrono::nanoseconds timeout) {
  return matches_->WaitUntil(
      [&participants](const std::multiset<std::uint64_t>& p) {
        return std::all_of(participants.begin(), participants.end(),
                           [&p](std::uint64_t id) { return p.count(id) != 0; });
      },
      std::chrono::steady_clock::now() + timeout);
}

template <class T>
bool DdsWriter<T>::Flush(std::chrono::nanoseconds timeout) {
  return writer_->wait_for_acknowledgments(ToDuration(timeout)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

template <class T>
std::unique_ptr<DdsReader<T>> DdsReader<T>::Create(DdsParticipant* bus) {
  eprosima::fastdds::dds::Topic* topic = bus->TopicOf<T>();
  namespace dds = eprosima::fastdds::dds;
  dds::DataReaderQos qos;
  if (bus->subscriber()->get_datareader_qos_from_profile(TopicTraits<T>::kReaderProfile, qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw runtime::Error(bus->options().qos_file + ": no data_reader profile '" +
                         TopicTraits<T>::kReaderProfile + "'");
  }
  // Real time: the reader judges a writer by its own lease (a lapse of a 100 ms writer lease read
  // with a 200 ms reader lease is reported after ~200 ms), so both ends get the short one.
  if (qos.liveliness().kind == dds::MANUAL_BY_TOPIC_LIVELINESS_QOS &&
      qos.liveliness().lease_duration != eprosima::fastrtps::c_TimeInfinite &&
      bus->options().liveliness_lease.count() > 0) {
    qos.liveliness().lease_duration = ToDuration(bus->options().liveliness_lease);
  }
  std::unique_ptr<DdsReader> r(new DdsReader());
  r->participant_ = bus;
  r->reader_ = bus->subscriber()->create_datareader(topic, qos);
  if (r->reader_ == nullptr) {
    throw runtime::Error(detail::EndpointRefused(*bus,
                                                 "cannot create the reader of " +
                                                     topic->get_name() + " (profile " +
                                                     TopicTraits<T>::kReaderProfile + ")",
                                                 "reading", topic->get_name()));
  }
  r->reader_->get_statuscondition().set_enabled_statuses(
      eprosima::fastdds::dds::StatusMask::data_available());
  r->waitset_.attach_condition(r->reader_->get_statuscondition());
  r->waitset_.attach_condition(r->wake_);
  return r;
}

template <class T>
DdsReader<T>::~DdsReader() {
  if (reader_ != nullptr) {
    waitset_.detach_condition(reader_->get_statuscondition());
    waitset_.detach_condition(wake_);
    participant_->subscriber()->delete_datareader(reader_);
  }
}

namespace detail {
/// A hash of a sample's writer (its publication handle): equal for the samples of one writer.
inline std::uint64_t WriterHash(const eprosima::fastdds::dds::SampleInfo& info) {
  std::uint64_t writer = 0;
  const eprosima::fastrtps::rtps::octet* handle = info.publication_handle.value;
  for (int b = 0; b < 16; ++b) writer = writer * 131 + handle[b];
  return writer;
}
/// A hash of an endpoint's participant (the GUID prefix, the first 12 bytes of its handle).
inline std::uint64_t ParticipantHash(const eprosima::fastdds::dds::InstanceHandle_t& handle) {
  std::uint64_t participant = 0;
  for (int b = 0; b < 12; ++b) participant = participant * 131 + handle.value[b];
  return participant;
}
/// A hash of a sample's writer's participant.
inline std::uint64_t ParticipantHash(const eprosima::fastdds::dds::SampleInfo& info) {
  return ParticipantHash(info.publication_handle);
}
}  // namespace detail

template <class T>
bool DdsReader<T>::TakeNext(T* sample, runtime::SampleInfo* out) {
  eprosima::fastdds::dds::SampleInfo info;
  while (reader_->take_next_sample(sample, &info) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;  // skip disposal and unregistration notices
    if (out != nullptr) {
      *out = runtime::SampleInfo{std::chrono::nanoseconds(info.reception_timestamp.to_ns() -
                                                          info.source_timestamp.to_ns()),
                                 detail::WriterHash(info), detail::ParticipantHash(info)};
    }
    return true;
  }
  return false;
}

template <class T>
int DdsReader<T>::TakeAll(Each each, void* context, int max) {
  eprosima::fastdds::dds::LoanableSequence<T> data;
  eprosima::fastdds::dds::SampleInfoSeq infos;
  if (reader_->take(data, infos, max) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return 0;
  }
  int taken = 0;
  for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
    if (!infos[i].valid_data) continue;
    each(&data[i],
         runtime::SampleInfo{std::chrono::nanoseconds(infos[i].reception_timestamp.to_ns() -
                                                      infos[i].source_timestamp.to_ns()),
                             detail::WriterHash(infos[i]), detail::ParticipantHash(infos[i])},
         context);
    ++taken;
  }
  reader_->return_loan(data, infos);
  return taken;
}

template <class T>
bool DdsReader<T>::Take(void* untyped, std::chrono::nanoseconds timeout,
                        runtime::SampleInfo* info) {
  T* sample = static_cast<T*>(untyped);
  if (TakeNext(sample, info)) return true;
  if (timeout <= std::chrono::nanoseconds::zero()) return false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    eprosima::fastdds::dds::ConditionSeq active;
    waitset_.wait(active, ToDuration(left));
    if (wake_.get_trigger_value()) {
      wake_.set_trigger_value(false);
      return TakeNext(sample, info);
    }
    if (TakeNext(sample, info)) return true;
  }
}

template <class T>
void DdsReader<T>::Wake() {
  wake_.set_trigger_value(true);
}

template <class T>
int DdsReader<T>::matched() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

template <class T>
int DdsReader<T>::alive_writers() const {
  eprosima::fastdds::dds::LivelinessChangedStatus status;
  reader_->get_liveliness_changed_status(status);
  // A writer deleted in good order (its process failed and exited) leaves the match but can
  // stay in the alive count: it is not alive for us once unmatched.
  return std::min(status.alive_count, matched());
}

}  // namespace roadrig::transport
