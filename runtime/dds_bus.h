#pragma once
// A process joined over Fast DDS (runtime/transport.h): its bus, one participant from the
// project's QoS file with the run id as its partition, and its process context beside it (the
// wall clock, the stop flag of SIGINT/SIGTERM, the participant's discovery).

#include <memory>
#include <string>

#include "runtime/bus.h"
#include "runtime/process_context.h"
#include "runtime/transport.h"

namespace roadrig::runtime {

class DdsBus final : public Joined {
 public:
  /// Joins the domain; throws Error naming what failed.
  explicit DdsBus(const transport::BusOptions& options);
  ~DdsBus() override;
  std::unique_ptr<UntypedWriter> CreateWriter(TopicId topic, const WriterOptions& options) override;
  std::unique_ptr<UntypedReader> CreateReader(TopicId topic) override;
  Clock& clock() override { return clock_; }
  const std::string& run_id() const override { return participant_->options().run_id; }
  bool stop_requested() const override;
  std::vector<Participant> Participants() const override { return participant_->Participants(); }
  bool secured() const override { return !participant_->options().security.dir.empty(); }
  transport::DdsParticipant& participant() { return *participant_; }

 private:
  std::unique_ptr<transport::DdsParticipant> participant_;
  WallClock clock_;
};

}  // namespace roadrig::runtime
