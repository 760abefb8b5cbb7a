#include "monitor/node/monitor_node.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

#include "monitor/core/live_view.h"
#include "monitor/core/step_stream.h"
#include "monitor/node/adapters.h"
#include "monitor/node/records.h"
#include "monitor/recording/inputs_file.h"
#include "monitor/recording/trace_file.h"
#include "runtime/header.h"
#include "runtime/histogram.h"
#include "runtime/log.h"
#include "runtime/status.h"

namespace roadrig::monitor_node {

namespace {

// The live view and the late-peer hint are for a person watching: wall clock. The protocol's
// waits are on the bus's clock.
using Clock = std::chrono::steady_clock;

int Fail(const std::string& what) {
  log::Error("failed: {}", what);
  return 1;
}

// ---- status of the peers ----

// The last status heard from each process, by role.
using Statuses = std::map<std::uint32_t, msg::ProcessStatus>;

void Hear(runtime::Reader<msg::ProcessStatus>* reader, const std::string& run_id, Statuses* heard) {
  msg::ProcessStatus s;
  while (reader->TryTake(&s)) {
    if (msg::RunId(s.header()) == run_id) (*heard)[s.header().source_id()] = s;
  }
}

// ---- one recorded topic ----

struct Topic {
  explicit Topic(const char* n) : name(n) {}
  const char* name;
  monitor::StepStream stream;
  node::DurationHistogram latency;
  bool seen = false;
  std::uint64_t newest = 0;  // the highest step received
  Clock::time_point last_arrival = Clock::now();

  std::uint64_t beyond = 0;  // samples of steps after the run's last (not of this run)

  monitor::StepStream::Kind Note(std::uint64_t step, std::chrono::nanoseconds publish_to_receive) {
    latency.Add(publish_to_receive);
    newest = seen ? std::max(newest, step) : step;
    seen = true;
    last_arrival = Clock::now();
    return stream.Feed(step);
  }
  bool Reached(std::uint64_t step) const { return seen && newest >= step; }
};

// ---- the recording ----

// The files of this monitor: trace.csv and inputs.csv from step 0, part files from where it
// joined otherwise. Opened at their first row.
class Files {
 public:
  explicit Files(std::string dir) : dir_(std::move(dir)) {}

  bool WriteTraceRow(std::uint64_t step, const monitor::TraceValues& row, std::string* error) {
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
  bool WriteInputsRow(const monitor::InputsRow& row, std::string* error) {
    if (inputs_name_.empty()) {
      inputs_name_ =
          row.step == 0 ? "inputs.csv" : "inputs.from" + std::to_string(row.step) + ".csv";
      if (!inputs_.Open(dir_ + "/" + inputs_name_, /*flush_rows=*/true, error)) return false;
    }
    if (!inputs_.Write(row)) {
      *error = "cannot write " + dir_ + "/" + inputs_name_;
      return false;
    }
    return true;
  }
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
  LiveView(const MonitorRun& run)
      : quiet_(run.quiet),
        fd_(run.view_fd),
        tty_(::isatty(run.view_fd) == 1),
        duration_s_(run.duration_s),
        step_s_(static_cast<double>(run.grid.exchange_step_ns) * 1e-9) {}

  void Update(std::uint64_t step, const monitor::TraceValues& row, const std::string& late,
              bool final_line) {
    if (quiet_) return;
    const auto now = Clock::now();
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

 private:
  bool quiet_;
  int fd_;
  bool tty_;
  double duration_s_;
  double step_s_;
  bool started_ = false;
  Clock::time_point last_;
  std::uint64_t last_step_ = 0;
};

// A producer is late when the plant waits for it: nothing of the step after the newest state
// has arrived for half a second.
std::string LatePeers(const Topic& state, const Topic& road, const Topic& driver) {
  std::string late;
  for (const Topic* t : {&road, &driver}) {
    const bool behind = !t->seen || (state.seen && t->newest <= state.newest);
    const double quiet_s = std::chrono::duration<double>(Clock::now() - t->last_arrival).count();
    if (behind && quiet_s > 0.5) {
      char text[64];
      std::snprintf(text, sizeof text, "%s%s late %.1f s", late.empty() ? "" : ", ", t->name,
                    quiet_s);
      late += text;
    }
  }
  return late;
}

}  // namespace

int RunMonitor(runtime::Bus* bus, const node::NodeOptions& options, const MonitorRun& run) {
  std::string error;
  std::unique_ptr<node::Control> control;
  std::unique_ptr<runtime::Reader<msg::VehicleState>> states;
  std::unique_ptr<runtime::Reader<msg::RoadSample>> roads;
  std::unique_ptr<runtime::Reader<msg::DriverCommand>> drivers;
  std::unique_ptr<runtime::Reader<msg::RunMetrics>> metrics;
  std::unique_ptr<runtime::Reader<msg::PlantReport>> reports;
  std::unique_ptr<runtime::Reader<msg::ProcessStatus>> statuses;
  std::unique_ptr<node::StatusReporter> status;
  try {
    control = node::Control::Create(
        bus, msg::kRoleMonitor, run.parameter_hash, run.grid.steps, run.grid.exchange_step_ns,
        msg::kReadsState | msg::kReadsRoad | msg::kReadsDriver | msg::kReadsMetrics,
        options.realtime);
    states = std::make_unique<runtime::Reader<msg::VehicleState>>(bus);
    roads = std::make_unique<runtime::Reader<msg::RoadSample>>(bus);
    drivers = std::make_unique<runtime::Reader<msg::DriverCommand>>(bus);
    metrics = std::make_unique<runtime::Reader<msg::RunMetrics>>(bus);
    reports = std::make_unique<runtime::Reader<msg::PlantReport>>(bus);
    statuses = std::make_unique<runtime::Reader<msg::ProcessStatus>>(bus);
    status = node::StatusReporter::Create(bus, msg::kRoleMonitor, run.grid.exchange_step_ns);
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  Statuses heard;
  Files files(run.out_dir);
  control->Announce(node::kReady);
  status->Set(node::kStatusReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  if (!control->WaitFor({msg::kRolePlant}, node::kStart, barrier, &error)) return Fail(error);
  status->Set(node::kStatusRunning);

  const std::uint64_t last_step = run.grid.steps;
  Topic state("state");
  Topic road("road");
  Topic driver("driver");
  LiveView view(run);
  monitor::TraceValues row{};
  const auto failed = [&](const std::string& what) {
    std::string close_error;
    files.Close(&close_error);  // what was written stays a valid prefix
    status->Set(node::kStatusFailed);
    // failure.json: the error, and the plant's account when it sent one (it does before an
    // abort: the policy's stop, a vanished peer).
    msg::PlantReport report;
    const bool have_report = reports->Take(&report, std::chrono::milliseconds(300));
    WriteJsonFile(run.out_dir + "/failure.json",
                  FailureJson(what, have_report ? &report : nullptr, files.trace_name()));
    return Fail(what + (files.trace_name().empty()
                            ? ""
                            : "; the trace up to here is in " + files.trace_path()));
  };
  // Road and driver samples: taken as they come, between the states, many at a time.
  std::vector<OwnerChange> owners;
  std::uint64_t owner = 0;
  bool catching_up = false;
  double newest_delta = 0.0;
  const auto on_road = [&](const msg::RoadSample& r, std::chrono::nanoseconds latency,
                           std::uint64_t /*writer*/ = 0) {
    if (msg::RunId(r.header()) != options.run_id) return;
    if (r.header().step() > last_step) {
      ++road.beyond;
      return;
    }
    road.Note(r.header().step(), latency);
  };
  const auto on_driver = [&](const msg::DriverCommand& d, std::chrono::nanoseconds latency,
                             std::uint64_t writer = 0) {
    if (msg::RunId(d.header()) != options.run_id) return;
    if (d.header().step() > last_step) {
      ++driver.beyond;
      return;
    }
    if (writer != 0 && writer != owner) {
      catching_up = !owners.empty();
      owner = writer;
      if (owners.size() < 1024) owners.push_back({d.header().step(), d.ownership_strength()});
    }
    // The new owner's samples of steps already recorded from the one before (both answer every
    // state; a new writer's first samples may arrive late, once it is matched): the switch, not
    // duplicates. The first sample of a step stays, as in the plant.
    if (catching_up) {
      if (driver.Reached(d.header().step())) return;
      catching_up = false;
    }
    // A driver that heard no state for a while sends its newest command again (a reader may
    // have dropped it during an ownership switch): the same step and value is no new sample.
    if (driver.Reached(d.header().step()) && d.header().step() == driver.newest &&
        d.delta_rad() == newest_delta) {
      return;
    }
    newest_delta = d.delta_rad();
    driver.Note(d.header().step(), latency);
  };
  constexpr int kBatch = 256;
  const auto take_inputs = [&]() {
    const auto road_sample = [&](const msg::RoadSample& r, const runtime::SampleInfo& i) {
      on_road(r, i.latency, i.writer);
    };
    const auto driver_sample = [&](const msg::DriverCommand& d, const runtime::SampleInfo& i) {
      on_driver(d, i.latency, i.writer);
    };
    while (roads->TakeAll(road_sample, kBatch) == kBatch) {
    }
    while (drivers->TakeAll(driver_sample, kBatch) == kBatch) {
    }
    return true;
  };
  // Every step's state; trace rows at the output interval, in order.
  bool write_failed = false;
  const auto on_state = [&](const msg::VehicleState& s, std::chrono::nanoseconds latency,
                            std::uint64_t /*writer*/ = 0) {
    if (msg::RunId(s.header()) != options.run_id || write_failed) return;
    status->BeginStep();
    const std::uint64_t k = s.header().step();
    const monitor::StepStream::Kind kind = state.Note(k, latency);
    // Only a new newest step goes into the trace: a duplicate or a late one cannot be put back in
    // order in a file written as the run goes (the record counts them).
    if (kind == monitor::StepStream::Kind::kInOrder ||
        kind == monitor::StepStream::Kind::kAfterGap) {
      row = ToTraceValues(s, run.grid.Time(k));
      if (static_cast<long long>(k) % run.exchange_steps_per_row == 0 &&
          !files.WriteTraceRow(k, row, &error)) {
        write_failed = true;
        return;
      }
      // inputs.csv: what the plant integrated at this step, as its state says.
      if (!files.WriteInputsRow(ToInputsRow(s, run.grid.Time(k)), &error)) {
        write_failed = true;
        return;
      }
      view.Update(k, row, LatePeers(state, road, driver), false);
    }
    status->EndStep(k + 1);
  };

  const auto timeout = std::chrono::duration<double>(options.peer_timeout_s);
  auto last_progress = bus->clock().Now();
  node::VanishWatch plant_watch(&bus->clock(),
                                options.realtime ? node::kRealtimeVanishGrace : node::kVanishGrace);
  while (!state.Reached(last_step)) {
    if (bus->stop_requested()) return failed("stopped");  // SIGINT/SIGTERM, even while data flows
    if (!take_inputs()) return failed(error);
    if (states->TakeAll([&](const msg::VehicleState& s, const runtime::SampleInfo& i) {
          on_state(s, i.latency, i.writer);
        }) > 0) {
      if (write_failed) return failed(error);
      last_progress = bus->clock().Now();
      continue;
    }
    // Nothing there: block on the state topic's WaitSet a little at a time, looking at the rest
    // in between.
    msg::VehicleState s;
    runtime::SampleInfo info;
    if (states->Take(&s, std::chrono::milliseconds(100), &info)) {
      on_state(s, info.latency);
      if (write_failed) return failed(error);
      last_progress = bus->clock().Now();
      continue;
    }
    std::string control_error;
    if (!control->Pump(std::chrono::milliseconds(0), &control_error)) {
      return failed(control_error);
    }
    Hear(statuses.get(), options.run_id, &heard);
    view.Update(state.newest, row, LatePeers(state, road, driver), false);
    // The plant's state writer lost liveliness after it was alive: the plant died or hung.
    if (plant_watch.Vanished(states->alive_writers())) {
      return failed("the plant vanished (its state writer lost liveliness) after step " +
                    std::to_string(state.newest));
    }
    if (bus->clock().Now() - last_progress > timeout) {
      return failed("no state for step " + std::to_string(state.seen ? state.newest + 1 : 0) +
                    " within " + std::to_string(options.peer_timeout_s) + " s");
    }
  }
  // The inputs of the last steps may still be on their way to this reader: wait for them on
  // the WaitSet of the one behind.
  const auto inputs_deadline = bus->clock().Now() + timeout;
  while (!(road.Reached(last_step) && driver.Reached(last_step)) &&
         bus->clock().Now() < inputs_deadline && !bus->stop_requested()) {
    if (!take_inputs()) return failed(error);
    runtime::SampleInfo info;
    if (!road.Reached(last_step)) {
      msg::RoadSample r;
      if (roads->Take(&r, std::chrono::milliseconds(100), &info)) on_road(r, info.latency);
    } else if (!driver.Reached(last_step)) {
      msg::DriverCommand d;
      if (drivers->Take(&d, std::chrono::milliseconds(100), &info)) on_driver(d, info.latency);
    }
  }
  if (!take_inputs()) return failed(error);
  view.Update(state.newest, row, "", true);
  for (Topic* t : {&state, &road, &driver}) t->stream.Finish(last_step);
  if (!files.Close(&error)) return failed(error);

  msg::RunMetrics m;
  bool have_metrics = false;
  const auto metrics_deadline = bus->clock().Now() + timeout;
  while (!have_metrics && bus->clock().Now() < metrics_deadline) {
    have_metrics = metrics->Take(&m, std::chrono::milliseconds(100));
  }
  if (!have_metrics) return failed("the plant's metrics did not arrive");
  msg::PlantReport report;
  bool have_report = false;
  while (!have_report && bus->clock().Now() < metrics_deadline) {
    have_report = reports->Take(&report, std::chrono::milliseconds(100));
  }
  if (!have_report) return failed("the plant's report did not arrive");
  // The recording (trace.csv, inputs.csv) comes from the state topic: complete when every state
  // arrived once and in order. The road and driver topics are recorded for what arrived (their
  // gaps are the plant's holds, in its account), not for the files.
  const bool complete = state.stream.complete();
  const bool input_topics_complete =
      road.stream.complete() && driver.stream.complete() && road.beyond == 0 && driver.beyond == 0;
  // The recording: where this monitor joined, its files, and per topic what arrived.
  std::uint64_t joined_at = 0;
  if (!files.trace_name().empty() && files.trace_name() != "trace.csv") {
    joined_at = std::stoull(files.trace_name().substr(std::string("trace.from").size()));
  }
  RecordingInfo recording{
      complete, input_topics_complete, joined_at, files.trace_name(), files.inputs_name(), {},
      owners};
  for (const Topic* t : {&state, &road, &driver}) {
    recording.topics.push_back({t->name, &t->stream, &t->latency, t->beyond});
  }
  if (!run.summary(m, files.trace_name().empty() ? "" : run.sha256_of_file(files.trace_path()),
                   RecordingJson(recording), PlantAccountJson(report))) {
    return failed("cannot write the summary");
  }
  if (!control->WaitFor({msg::kRolePlant}, node::kEnd, barrier, &error)) return failed(error);
  // The plant said done before its end; the producers said it after their last sample. A short
  // wait for whatever is still on its way, then the file (what was heard, named by role).
  status->Set(complete ? node::kStatusDone : node::kStatusFailed, state.stream.samples());
  const auto status_deadline = bus->clock().Now() + std::chrono::seconds(2);
  Hear(statuses.get(), options.run_id, &heard);
  while (bus->clock().Now() < status_deadline) {
    bool all_ended = heard.size() >= 4;
    for (const auto& [role, s] : heard) all_ended = all_ended && s.state() >= node::kStatusDone;
    if (all_ended) break;
    msg::ProcessStatus s;
    if (statuses->Take(&s, std::chrono::milliseconds(100)) &&
        msg::RunId(s.header()) == options.run_id) {
      heard[s.header().source_id()] = s;
    }
  }
  const std::string status_path = run.out_dir + "/status.json";
  if (!WriteJsonFile(status_path, StatusesJson(heard))) return Fail("cannot write " + status_path);
  if (!complete) {
    const monitor::StepStream& st = state.stream;
    return Fail("the recording is incomplete: state: " + std::to_string(st.missing()) +
                " steps missing, " + std::to_string(st.duplicates()) + " duplicates, " +
                std::to_string(st.out_of_order()) + " out of order" +
                (st.notes().empty() ? "" : " (first: " + st.notes()[0] + ")") + "; see " +
                run.out_dir + "/summary.json");
  }

  std::printf("roadrig monitor: %s\n", files.trace_path().c_str());
  return 0;
}

int RunMonitorNode(const node::NodeOptions& options, const MonitorRun& run) {
  node::InstallStopHandlers();
  std::unique_ptr<runtime::Bus> bus;
  try {
    bus = node::JoinBus(options, "roadrig monitor");
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  return RunMonitor(bus.get(), options, run);
}

}  // namespace roadrig::monitor_node
