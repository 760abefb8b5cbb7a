#include "runtime/dds_bus.h"

#include <type_traits>

#include "runtime/node_common.h"

namespace roadrig::runtime {

DdsBus::DdsBus(const transport::BusOptions& options)
    : participant_(transport::DdsParticipant::Create(options)) {}

DdsBus::~DdsBus() = default;

bool DdsBus::stop_requested() const { return node::StopRequested(); }

std::unique_ptr<UntypedWriter> DdsBus::CreateWriter(TopicId topic, const WriterOptions& o) {
  return WithTopicType(topic, [&](auto* type) -> std::unique_ptr<UntypedWriter> {
    using T = std::remove_pointer_t<decltype(type)>;
    return transport::DdsWriter<T>::Create(participant_.get(), o.ownership_strength);
  });
}

std::unique_ptr<UntypedReader> DdsBus::CreateReader(TopicId topic) {
  return WithTopicType(topic, [&](auto* type) -> std::unique_ptr<UntypedReader> {
    using T = std::remove_pointer_t<decltype(type)>;
    return transport::DdsReader<T>::Create(participant_.get());
  });
}

}  // namespace roadrig::runtime
