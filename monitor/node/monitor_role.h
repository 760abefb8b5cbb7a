#pragma once
// The monitor role: records the state topic of a run as it comes, shows the run live, and at the
// end writes the run's records (monitor/node/records.h).

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "idl/roadrig.h"
#include "monitor/core/inputs_format.h"
#include "monitor/core/step_stream.h"
#include "monitor/core/trace_format.h"
#include "monitor/node/monitor_node.h"
#include "monitor/recording/inputs_file.h"
#include "monitor/recording/trace_file.h"
#include "runtime/bus.h"
#include "runtime/clock.h"
#include "runtime/control.h"
#include "runtime/histogram.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::monitor_node {

/// Ready, the plant's start, then every state as it comes (trace and inputs rows written as the
/// run goes), then the plant's metrics and account, summary.json, the end and status.json. A run
/// whose recording is incomplete fails; a failure from the start until status.json writes
/// failure.json. Configure makes every reader; the files are opened at their first row. `run`
/// outlives the role.
class MonitorRole final : public runtime::Role {
 public:
  MonitorRole(const node::NodeOptions& options, const MonitorRun& run);

  void Configure(runtime::Bus* bus, runtime::ProcessContext* process) override;
  bool Activate(std::string* error) override;
  StepResult Step(const runtime::StepTime& time, std::string* error) override;
  bool PeersThere(std::string* error) override;
  std::string Awaited() const override;
  double patience_s() const override { return options_.peer_timeout_s; }
  std::string Failure(const std::string& what) override;
  bool Finish(std::string* error) override;
  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& error) override;
  void Shutdown() override;

 private:
  // ---- status of the peers ----

  // The last status heard from each process, by role.
  using Statuses = std::map<msg::Role, msg::ProcessStatus>;

  // Takes the statuses there into heard_ (Keep).
  void Hear();
  // A status of this run is kept by its role; one whose source_id is no role is dropped, the
  // first of each process named in the log.
  void Keep(const msg::ProcessStatus& s, std::uint64_t participant);

  // ---- one recorded topic ----

  struct Topic {
    explicit Topic(const char* n) : name(n) {}
    const char* name;
    monitor::StepStream stream;
    node::DurationHistogram latency;
    bool seen = false;
    std::uint64_t newest = 0;           // the highest step received
    runtime::TimePoint last_arrival{};  // on the process's clock

    std::uint64_t beyond = 0;  // samples of steps after the run's last (not of this run)

    monitor::StepStream::Kind Note(std::uint64_t step, std::chrono::nanoseconds publish_to_receive,
                                   runtime::TimePoint now);
    bool Reached(std::uint64_t step) const { return seen && newest >= step; }
  };

  // ---- the recording ----

  // The files of this monitor: trace.csv and inputs.csv from step 0, part files from where it
  // joined otherwise. Opened at their first row.
  class Files {
   public:
    explicit Files(std::string dir) : dir_(std::move(dir)) {}

    bool WriteTraceRow(std::uint64_t step, const monitor::TraceValues& row, std::string* error);
    bool WriteInputsRow(const monitor::InputsRow& row, std::string* error);
    bool Close(std::string* error) { return trace_.Close(error) && inputs_.Close(error); }
    std::string trace_path() const { return dir_ + "/" + trace_name_; }
    const std::string& trace_name() const { return trace_name_; }
    const std::string& inputs_name() const { return inputs_name_; }

   private:
    std::string dir_;
    std::string trace_name_;
    std::string inputs_name_;
    monitor::TraceWriter trace_;
    monitor::InputsWriter inputs_;
  };

  // ---- the live view ----

  class LiveView {
   public:
    LiveView(const MonitorRun& run);

    /// `now` on the process's clock: the wall clock in a process, so that steps/s is what a person
    /// watching sees.
    void Update(runtime::TimePoint now, std::uint64_t step, const monitor::TraceValues& row,
                const std::string& late, bool final_line);

   private:
    bool quiet_;
    int fd_;
    bool tty_;
    double duration_s_;
    double step_s_;
    bool started_ = false;
    runtime::TimePoint last_;
    std::uint64_t last_step_ = 0;
  };

  // A producer is late when the plant waits for it: no new state for half a second, and the
  // producer's newest status (every 500 ms, node::StatusReporter) has not done the step after the
  // newest state.
  static std::string LatePeers(const Topic& state, const Statuses& heard, runtime::TimePoint now);

  // A failure of the recording: failure.json says `what`; the log adds where the trace is.
  StepResult Failed(const std::string& what, std::string* error);
  bool FinishFailed(const std::string& what, std::string* error);

  // Every step's state; trace rows at the output interval, in order.
  void OnState(const msg::VehicleState& s, std::chrono::nanoseconds latency);

  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const MonitorRun& run_;
  const std::uint64_t last_step_;
  Files files_;
  LiveView view_;
  const std::chrono::duration<double> timeout_;
  const std::chrono::milliseconds barrier_;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Reader<msg::VehicleState>> states_;
  std::unique_ptr<runtime::Reader<msg::RunMetrics>> metrics_;
  std::unique_ptr<runtime::Reader<msg::PlantReport>> reports_;
  std::unique_ptr<runtime::Reader<msg::ProcessStatus>> statuses_;
  std::unique_ptr<node::StatusReporter> status_;
  std::optional<node::VanishWatch> plant_watch_;
  Statuses heard_;
  std::set<std::uint64_t> unreadable_;  // participants whose statuses were dropped (Keep)
  Topic state_{"state"};
  monitor::TraceValues row_{};
  bool write_failed_ = false;
  std::string write_error_;
  std::string failure_;         // what failure.json says
  bool plain_failure_ = false;  // a failure that writes no failure.json
};

}  // namespace roadrig::monitor_node
