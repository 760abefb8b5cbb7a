#include "runtime/dds_bus.h"

#include "runtime/node_common.h"

namespace roadrig::runtime {

namespace {

template <class T>
class DdsWriter final : public UntypedWriter {
 public:
  DdsWriter(transport::Bus* bus, std::uint32_t strength) {
    std::string error;
    writer_ = transport::Writer<T>::Create(bus, &error, strength);
    if (!writer_) throw Error(error);
  }
  bool Write(const void* sample) override { return writer_->Write(*static_cast<const T*>(sample)); }
  int matched() const override { return writer_->matched(); }
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout) override {
    return writer_->WaitForReaders(count,
                                   std::chrono::duration_cast<std::chrono::milliseconds>(timeout));
  }
  bool Flush(std::chrono::nanoseconds timeout) override {
    return writer_->Flush(std::chrono::duration_cast<std::chrono::milliseconds>(timeout));
  }

 private:
  std::unique_ptr<transport::Writer<T>> writer_;
};

template <class T>
class DdsReader final : public UntypedReader {
 public:
  explicit DdsReader(transport::Bus* bus) {
    std::string error;
    reader_ = transport::Reader<T>::Create(bus, &error);
    if (!reader_) throw Error(error);
  }
  bool Take(void* sample, std::chrono::nanoseconds timeout, SampleInfo* info) override {
    T* s = static_cast<T*>(sample);
    std::chrono::nanoseconds latency{0};
    std::uint64_t writer = 0;
    const bool got = timeout.count() <= 0
                         ? reader_->TryTakeFrom(s, &latency, &writer)
                         : reader_->TakeWithinFrom(
                               s, std::chrono::duration_cast<std::chrono::milliseconds>(timeout),
                               &latency, &writer);
    if (got && info != nullptr) *info = SampleInfo{latency, writer};
    return got;
  }
  int TakeAll(Each each, void* context, int max) override {
    return reader_->TakeAll(
        [each, context](const T& s, std::chrono::nanoseconds latency, std::uint64_t writer) {
          each(&s, SampleInfo{latency, writer}, context);
        },
        max);
  }
  void Wake() override { reader_->Wake(); }
  int matched() const override { return reader_->matched(); }
  int alive_writers() const override { return reader_->alive_writers(); }

 private:
  std::unique_ptr<transport::Reader<T>> reader_;
};

template <class T>
std::unique_ptr<UntypedWriter> W(transport::Bus* bus, const WriterOptions& o) {
  return std::make_unique<DdsWriter<T>>(bus, o.ownership_strength);
}
template <class T>
std::unique_ptr<UntypedReader> R(transport::Bus* bus) {
  return std::make_unique<DdsReader<T>>(bus);
}

}  // namespace

DdsBus::DdsBus(const transport::BusOptions& options) {
  std::string error;
  participant_ = transport::Bus::Create(options, &error);
  if (!participant_) throw Error(error);
}

DdsBus::~DdsBus() = default;

bool DdsBus::stop_requested() const { return node::StopRequested(); }

std::unique_ptr<UntypedWriter> DdsBus::CreateWriter(TopicId topic, const WriterOptions& o) {
  transport::Bus* b = participant_.get();
  switch (topic) {
    case TopicId::kRoad:
      return W<msg::RoadSample>(b, o);
    case TopicId::kDriver:
      return W<msg::DriverCommand>(b, o);
    case TopicId::kState:
      return W<msg::VehicleState>(b, o);
    case TopicId::kProgress:
      return W<msg::Progress>(b, o);
    case TopicId::kControl:
      return W<msg::RunControl>(b, o);
    case TopicId::kMetrics:
      return W<msg::RunMetrics>(b, o);
    case TopicId::kPlantReport:
      return W<msg::PlantReport>(b, o);
    case TopicId::kStatus:
      return W<msg::ProcessStatus>(b, o);
  }
  throw Error("no such topic");
}

std::unique_ptr<UntypedReader> DdsBus::CreateReader(TopicId topic) {
  transport::Bus* b = participant_.get();
  switch (topic) {
    case TopicId::kRoad:
      return R<msg::RoadSample>(b);
    case TopicId::kDriver:
      return R<msg::DriverCommand>(b);
    case TopicId::kState:
      return R<msg::VehicleState>(b);
    case TopicId::kProgress:
      return R<msg::Progress>(b);
    case TopicId::kControl:
      return R<msg::RunControl>(b);
    case TopicId::kMetrics:
      return R<msg::RunMetrics>(b);
    case TopicId::kPlantReport:
      return R<msg::PlantReport>(b);
    case TopicId::kStatus:
      return R<msg::ProcessStatus>(b);
  }
  throw Error("no such topic");
}

}  // namespace roadrig::runtime
