#include "runtime/dds_bus.h"

#include <type_traits>

#include "runtime/node_common.h"

namespace roadrig::runtime {

namespace {

template <class T>
class DdsWriter final : public UntypedWriter {
 public:
  DdsWriter(transport::Bus* bus, std::uint32_t strength)
      : writer_(transport::Writer<T>::Create(bus, strength)) {}
  bool Write(const void* sample) override { return writer_->Write(*static_cast<const T*>(sample)); }
  int matched() const override { return writer_->matched(); }
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout) override {
    return writer_->WaitForReaders(count, timeout);
  }
  bool WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                        std::chrono::nanoseconds timeout) override {
    return writer_->WaitForReadersOf(participants, timeout);
  }
  bool Flush(std::chrono::nanoseconds timeout) override { return writer_->Flush(timeout); }

 private:
  std::unique_ptr<transport::Writer<T>> writer_;
};

template <class T>
class DdsReader final : public UntypedReader {
 public:
  explicit DdsReader(transport::Bus* bus) : reader_(transport::Reader<T>::Create(bus)) {}
  bool Take(void* sample, std::chrono::nanoseconds timeout, SampleInfo* info) override {
    T* s = static_cast<T*>(sample);
    std::chrono::nanoseconds latency{0};
    std::uint64_t writer = 0;
    std::uint64_t participant = 0;
    const bool got = timeout.count() <= 0
                         ? reader_->TryTakeFrom(s, &latency, &writer, &participant)
                         : reader_->TakeWithinFrom(s, timeout, &latency, &writer, &participant);
    if (got && info != nullptr) *info = SampleInfo{latency, writer, participant};
    return got;
  }
  int TakeAll(Each each, void* context, int max) override {
    return reader_->TakeAll(
        [each, context](const T& s, std::chrono::nanoseconds latency, std::uint64_t writer,
                        std::uint64_t participant) {
          each(&s, SampleInfo{latency, writer, participant}, context);
        },
        max);
  }
  void Wake() override { reader_->Wake(); }
  int matched() const override { return reader_->matched(); }
  int alive_writers() const override { return reader_->alive_writers(); }

 private:
  std::unique_ptr<transport::Reader<T>> reader_;
};

}  // namespace

DdsBus::DdsBus(const transport::BusOptions& options)
    : participant_(transport::Bus::Create(options)) {}

DdsBus::~DdsBus() = default;

bool DdsBus::stop_requested() const { return node::StopRequested(); }

std::unique_ptr<UntypedWriter> DdsBus::CreateWriter(TopicId topic, const WriterOptions& o) {
  return WithTopicType(topic, [&](auto* type) -> std::unique_ptr<UntypedWriter> {
    using T = std::remove_pointer_t<decltype(type)>;
    return std::make_unique<DdsWriter<T>>(participant_.get(), o.ownership_strength);
  });
}

std::unique_ptr<UntypedReader> DdsBus::CreateReader(TopicId topic) {
  return WithTopicType(topic, [&](auto* type) -> std::unique_ptr<UntypedReader> {
    using T = std::remove_pointer_t<decltype(type)>;
    return std::make_unique<DdsReader<T>>(participant_.get());
  });
}

}  // namespace roadrig::runtime
