#include "monitor/node/monitor_role.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "monitor/core/live_view.h"
#include "monitor/node/adapters.h"
#include "monitor/node/records.h"
#include "runtime/barrier.h"
#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::monitor_node {

void MonitorRole::Hear() {
  msg::ProcessStatus s;
  runtime::SampleInfo info;
  while (statuses_->TryTake(&s, &info)) Keep(s, info.participant);
}

void MonitorRole::Keep(const msg::ProcessStatus& s, std::uint64_t participant) {
  if (msg::RunId(s.header()) != options_.run_id) return;
  const std::string invalid = InvalidStatus(s);
  if (invalid.empty()) {
    heard_[s.header().source_id()] = s;
  } else if (unreadable_.insert(participant).second) {
    log::Warn("status topic: {}: the statuses of participant {:016x} are dropped", invalid,
              participant);
  }
}

monitor::StepStream::Kind MonitorRole::Topic::Note(std::uint64_t step,
                                                   std::chrono::nanoseconds publish_to_receive,
                                                   runtime::TimePoint now) {
  latency.Add(publish_to_receive);
  newest = seen ? std::max(newest, step) : step;
  seen = true;
  last_arrival = now;
  return stream.Feed(step);
}

bool MonitorRole::Files::WriteTraceRow(std::uint64_t step, const monitor::TraceValues& row,
                                       std::string* error) {
  if (trace_name_.empty()) {
    trace_name_ = step == 0 ? "trace.csv" : "trace.from" + std::to_string(step) + ".csv";
    if (!trace_.Open(dir_ + "/" + trace_name_, /*flush_rows=*/true, error)) return false;
  }
  if (!trace_.Write(row)) {
    *error = "cannot write " + trace_path();
    return false;
  }
  return true;
}

bool MonitorRole::Files::WriteInputsRow(const monitor::InputsRow& row, std::string* error) {
  if (inputs_name_.empty()) {
    inputs_name_ = row.step == 0 ? "inputs.csv" : "inputs.from" + std::to_string(row.step) + ".csv";
    if (!inputs_.Open(dir_ + "/" + inputs_name_, /*flush_rows=*/true, error)) return false;
  }
  if (!inputs_.Write(row)) {
    *error = "cannot write " + dir_ + "/" + inputs_name_;
    return false;
  }
  return true;
}

MonitorRole::LiveView::LiveView(const MonitorRun& run)
    : quiet_(run.quiet),
      fd_(run.view_fd),
      tty_(::isatty(run.view_fd) == 1),
      duration_s_(run.duration_s),
      step_s_(static_cast<double>(run.grid.exchange_step_ns) * 1e-9) {}

void MonitorRole::LiveView::Update(runtime::TimePoint now, std::uint64_t step,
                                   const monitor::TraceValues& row, const std::string& late,
                                   bool final_line) {
  if (quiet_) return;
  const auto period = tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
  if (!started_) {
    started_ = true;
    last_ = now;
    last_step_ = step;
    return;
  }
  if (!final_line && now - last_ < period) return;
  const double wall = std::chrono::duration<double>(now - last_).count();
  const double steps_per_s = wall > 0.0 ? static_cast<double>(step - last_step_) / wall : 0.0;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  // Trace columns (Appendix B): phi 4, theta 5, psi 6, ay 25.
  monitor::LiveFigures f;
  f.t_s = static_cast<double>(step) * step_s_;
  f.duration_s = duration_s_;
  f.steps_per_s = steps_per_s;
  f.realtime_factor = steps_per_s * step_s_;
  f.roll_deg = row[4] * kDeg;
  f.pitch_deg = row[5] * kDeg;
  f.yaw_deg = row[6] * kDeg;
  f.ay_m_per_s2 = row[25];
  f.late = late;
  const std::string line = monitor::LiveLine(f);
  if (tty_) {
    ::dprintf(fd_, "\r%s\x1b[K%s", line.c_str(), final_line ? "\n" : "");
  } else {
    ::dprintf(fd_, "roadrig monitor: %s\n", line.c_str());
  }
  last_ = now;
  last_step_ = step;
}

std::string MonitorRole::LatePeers(const Topic& state, const Statuses& heard,
                                   runtime::TimePoint now) {
  std::string late;
  const double quiet_s = std::chrono::duration<double>(now - state.last_arrival).count();
  if (quiet_s <= 0.5) return late;
  for (const auto& [role, status] : heard) {
    if (role != msg::kRoleRoad && role != msg::kRoleDriver) continue;
    if (state.seen && status.steps_done() > state.newest + 1) continue;
    char text[64];
    std::snprintf(text, sizeof text, "%s%s late %.1f s", late.empty() ? "" : ", ",
                  role == msg::kRoleRoad ? "road" : "driver", quiet_s);
    late += text;
  }
  return late;
}

MonitorRole::MonitorRole(const node::NodeOptions& options, const MonitorRun& run)
    : options_(options),
      run_(run),
      last_step_(run.grid.steps),
      files_(run.out_dir),
      view_(run),
      timeout_(options.peer_timeout_s),
      barrier_(std::llround(options.barrier_timeout_s * 1000)) {}

void MonitorRole::Configure(runtime::Bus* bus, runtime::ProcessContext* process) {
  process_ = process;
  control_ = node::Control::Create(
      bus, process,
      {msg::kRoleMonitor, run_.parameter_hash, run_.grid.steps, run_.grid.exchange_step_ns,
       msg::kReadsState | msg::kReadsMetrics, options_.realtime});
  control_->Apply(options_);
  states_ = std::make_unique<runtime::Reader<msg::VehicleState>>(bus);
  metrics_ = std::make_unique<runtime::Reader<msg::RunMetrics>>(bus);
  reports_ = std::make_unique<runtime::Reader<msg::PlantReport>>(bus);
  statuses_ = std::make_unique<runtime::Reader<msg::ProcessStatus>>(bus);
  // One run per run id (docs/protocol.md): the states, metrics and report of its plant only,
  // the inputs of none known to be another run's; every reader held while at the barrier, so
  // that another run on this run id is never held up by this one.
  node::Control* c = control_.get();
  const auto ours = [c](std::uint64_t p) { return c->binding().FromOurPlant(p); };
  states_->AcceptOnly(ours, &process->clock());
  metrics_->AcceptOnly(ours, &process->clock());
  reports_->AcceptOnly(ours, &process->clock());
  control_->NeedsWriter([this] { return states_->matched(); }, "a writer of the state topic");
  control_->WhileWaiting([this] {
    states_->Hold();
    metrics_->Hold();
    reports_->Hold();
  });
  status_ =
      node::StatusReporter::Create(bus, process, msg::kRoleMonitor, run_.grid.exchange_step_ns);
  plant_watch_.emplace(node::VanishWatch::For(&process->clock(), options_.realtime));
}

bool MonitorRole::Activate(std::string* error) {
  if (!node::JoinStart(options_, control_.get(), status_.get(), error)) {
    plain_failure_ = true;  // nothing recorded: no failure.json
    return false;
  }
  status_->Set(node::kStatusRunning);
  state_.last_arrival = process_->clock().Now();
  return true;
}

runtime::Role::StepResult MonitorRole::Step(const runtime::StepTime& time, std::string* error) {
  if (state_.Reached(last_step_)) return StepResult::kDone;
  if (states_->TakeAll([this](const msg::VehicleState& s, const runtime::SampleInfo& i) {
        OnState(s, i.latency);
      }) > 0) {
    plant_watch_->Heard();  // a state proves the plant alive
    if (write_failed_) return Failed(write_error_, error);
    return StepResult::kProgress;
  }
  // Nothing there: block on the state topic's WaitSet for the period, looking at the rest after.
  msg::VehicleState s;
  runtime::SampleInfo info;
  if (states_->Take(&s, time.period, &info)) {
    plant_watch_->Heard();
    OnState(s, info.latency);
    if (write_failed_) return Failed(write_error_, error);
    return StepResult::kProgress;
  }
  std::string control_error;
  if (!control_->Pump(std::chrono::milliseconds(0), &control_error)) {
    // Asked to stop too (SIGINT/SIGTERM reach every process of a launch; the plant's abort
    // may be heard first on a busy machine): the monitor's own stop is what it says.
    return Failed(process_->stop_requested() ? "stopped" : control_error, error);
  }
  Hear();
  const runtime::TimePoint now = process_->clock().Now();
  view_.Update(now, state_.newest, row_, LatePeers(state_, heard_, now), false);
  return StepResult::kWaiting;
}

bool MonitorRole::PeersThere(std::string* error) {
  // The plant's state writer vanished (node::VanishWatch): the plant died, hung or was cut off.
  if (!plant_watch_->Vanished(states_->alive_writers(), states_->matched())) return true;
  Failed(std::string("the plant vanished (state: ") + plant_watch_->why() + ") after step " +
             std::to_string(state_.newest),
         error);
  return false;
}

std::string MonitorRole::Awaited() const {
  return "state for step " + std::to_string(state_.seen ? state_.newest + 1 : 0);
}

std::string MonitorRole::Failure(const std::string& what) {
  std::string error;
  Failed(what, &error);
  return error;
}

bool MonitorRole::Finish(std::string* error) {
  view_.Update(process_->clock().Now(), state_.newest, row_, "", true);
  state_.stream.Finish(last_step_);
  std::string close_error;
  if (!files_.Close(&close_error)) return FinishFailed(close_error, error);

  // The plant's metrics and report, within one peer timeout from here.
  msg::RunMetrics m;
  msg::PlantReport report;
  const auto within = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout_);
  const runtime::TimePoint metrics_deadline = process_->clock().Now() + within;
  runtime::Waited waited = runtime::WaitWithin(
      *process_, within, [&](std::chrono::nanoseconds slice) { return metrics_->Take(&m, slice); });
  if (waited == runtime::Waited::kStopped) return FinishFailed("stopped", error);
  if (waited != runtime::Waited::kDone) {
    return FinishFailed("the plant's metrics did not arrive", error);
  }
  const runtime::TimePoint now = process_->clock().Now();
  waited = runtime::WaitWithin(
      *process_, now < metrics_deadline ? metrics_deadline - now : std::chrono::nanoseconds::zero(),
      [&](std::chrono::nanoseconds slice) { return reports_->Take(&report, slice); });
  if (waited == runtime::Waited::kStopped) return FinishFailed("stopped", error);
  if (waited != runtime::Waited::kDone) {
    return FinishFailed("the plant's report did not arrive", error);
  }
  if (const std::string invalid = InvalidReport(report); !invalid.empty()) {
    return FinishFailed("plant_report topic: " + invalid, error);
  }
  // The recording (trace.csv, inputs.csv) comes from the state topic: complete when every
  // state arrived once and in order. The road and driver topics are the plant's account (it
  // reads them; this monitor does not, two deliveries a step fewer): complete when every step
  // integrated its own sample of each, none held, none refused.
  const bool complete = state_.stream.complete();
  const bool input_topics_complete = InputTopicsComplete(report);
  // The recording: where this monitor joined, its files, and per topic what arrived.
  std::uint64_t joined_at = 0;
  if (!files_.trace_name().empty() && files_.trace_name() != "trace.csv") {
    joined_at = std::stoull(files_.trace_name().substr(std::string("trace.from").size()));
  }
  RecordingInfo recording{complete,
                          input_topics_complete,
                          joined_at,
                          files_.trace_name(),
                          files_.inputs_name(),
                          {},
                          DriverOwnersOf(report),
                          report.driver_owner_changes(),
                          SourcesOf(report),
                          report.header().step()};
  recording.topics.push_back({state_.name, &state_.stream, &state_.latency, state_.beyond});
  if (!run_.summary(m, files_.trace_name().empty() ? "" : run_.sha256_of_file(files_.trace_path()),
                    RecordingJson(recording), PlantAccountJson(report))) {
    return FinishFailed("cannot write the summary", error);
  }
  if (control_->WaitFor({msg::kRolePlant}, msg::kCommandEnd, barrier_, error) !=
      node::WaitOutcome::kDone) {
    return FinishFailed(*error, error);
  }
  // The plant said done before its end; the producers said it after their last sample. A
  // short wait for whatever is still on its way, then the file (what was heard, by role).
  status_->Set(complete ? node::kStatusDone : node::kStatusFailed, state_.stream.samples());
  Hear();
  runtime::WaitWithin(*process_, std::chrono::seconds(2), [this](std::chrono::nanoseconds slice) {
    bool all_ended = heard_.size() >= 4;
    for (const auto& [role, s] : heard_) all_ended = all_ended && s.state() >= node::kStatusDone;
    if (all_ended) return true;
    msg::ProcessStatus s;
    runtime::SampleInfo info;
    if (statuses_->Take(&s, slice, &info)) Keep(s, info.participant);
    return false;
  });
  plain_failure_ = true;  // from here on the files are complete: no failure.json
  const std::string status_path = run_.out_dir + "/status.json";
  if (!WriteJsonFile(status_path, StatusesJson(heard_), error)) return false;
  if (!complete) {
    const monitor::StepStream& st = state_.stream;
    *error = "the recording is incomplete: state: " + std::to_string(st.missing()) +
             " steps missing, " + std::to_string(st.duplicates()) + " duplicates, " +
             std::to_string(st.out_of_order()) + " out of order" +
             (st.notes().empty() ? "" : " (first: " + st.notes()[0] + ")") + "; see " +
             run_.out_dir + "/summary.json";
    return false;
  }
  std::printf("roadrig monitor: %s\n", files_.trace_path().c_str());
  return true;
}

void MonitorRole::OnFailure(const std::string& error) {
  if (plain_failure_ || !status_) return;
  std::string close_error;
  files_.Close(&close_error);  // what was written stays a valid prefix
  status_->Set(node::kStatusFailed);
  // failure.json: the error, and the plant's account when it sent one (it does before an
  // abort: the policy's stop, a vanished peer).
  msg::PlantReport report;
  bool have_report = reports_->Take(&report, std::chrono::milliseconds(300));
  if (const std::string invalid = have_report ? InvalidReport(report) : ""; !invalid.empty()) {
    log::Warn("plant_report topic: {}: failure.json is written without it", invalid);
    have_report = false;
  }
  std::string write_error;
  if (!WriteJsonFile(run_.out_dir + "/failure.json",
                     FailureJson(failure_.empty() ? error : failure_,
                                 have_report ? &report : nullptr, files_.trace_name()),
                     &write_error)) {
    log::Error("{}", write_error);
  }
}

void MonitorRole::Shutdown() {
  status_.reset();
  statuses_.reset();
  reports_.reset();
  metrics_.reset();
  states_.reset();
  control_.reset();
}

runtime::Role::StepResult MonitorRole::Failed(const std::string& what, std::string* error) {
  failure_ = what;
  *error =
      what +
      (files_.trace_name().empty() ? "" : "; the trace up to here is in " + files_.trace_path());
  return StepResult::kFailed;
}

bool MonitorRole::FinishFailed(const std::string& what, std::string* error) {
  Failed(what, error);
  return false;
}

void MonitorRole::OnState(const msg::VehicleState& s, std::chrono::nanoseconds latency) {
  if (msg::RunId(s.header()) != options_.run_id || write_failed_) return;
  status_->BeginStep();
  const std::uint64_t k = s.header().step();
  const runtime::TimePoint now = process_->clock().Now();
  const monitor::StepStream::Kind kind = state_.Note(k, latency, now);
  // Only a new newest step goes into the trace: a duplicate or a late one cannot be put back
  // in order in a file written as the run goes (the record counts them).
  if (kind == monitor::StepStream::Kind::kInOrder || kind == monitor::StepStream::Kind::kAfterGap) {
    row_ = ToTraceValues(s, run_.grid.Time(k));
    if (static_cast<long long>(k) % run_.exchange_steps_per_row == 0 &&
        !files_.WriteTraceRow(k, row_, &write_error_)) {
      write_failed_ = true;
      return;
    }
    // inputs.csv: what the plant integrated at this step, as its state says.
    if (!files_.WriteInputsRow(ToInputsRow(s, run_.grid.Time(k)), &write_error_)) {
      write_failed_ = true;
      return;
    }
    view_.Update(now, k, row_, LatePeers(state_, heard_, now), false);
  }
  status_->EndStep(k + 1);
}

}  // namespace roadrig::monitor_node
