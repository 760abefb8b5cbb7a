#include "monitor/node/monitor_node.h"

#include <cstdio>
#include <map>

#include "idl/header.h"
#include "idl/status.h"
#include "monitor/core/trace_writer.h"
#include "monitor/node/adapters.h"

namespace roadrig::monitor_node {

namespace {
int Fail(const std::string& what) {
  std::fprintf(stderr, "roadrig monitor: failed: %s\n", what.c_str());
  return 1;
}

// The last status heard from each process, by role.
using Statuses = std::map<std::uint32_t, msg::ProcessStatus>;

void Hear(transport::Reader<msg::ProcessStatus>* reader, const std::string& run_id,
          Statuses* heard) {
  msg::ProcessStatus s;
  while (reader->TryTake(&s)) {
    if (msg::RunId(s.header()) == run_id) (*heard)[s.header().source_id()] = s;
  }
}

// status.json: every process's last state, steps done and step compute times (wall clock, so
// not part of the deterministic results; microseconds to the nanosecond they were measured in).
bool WriteStatuses(const std::string& path, const Statuses& heard) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "{\n  \"processes\": {");
  const char* sep = "\n";
  for (const auto& [role, s] : heard) {
    std::fprintf(f,
                 "%s    \"%s\": {\"state\": \"%s\", \"steps_done\": %llu, "
                 "\"step_compute_us\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
                 "\"late_samples\": %llu}",
                 sep, node::RoleName(role), node::StatusStateName(s.state()),
                 static_cast<unsigned long long>(s.steps_done()), s.step_compute_p50_us(),
                 s.step_compute_p99_us(), s.step_compute_max_us(),
                 static_cast<unsigned long long>(s.late_samples()));
    sep = ",\n";
  }
  std::fprintf(f, "\n  }\n}\n");
  return std::fclose(f) == 0;
}
}  // namespace

int RunMonitorNode(const node::NodeOptions& options, const MonitorRun& run) {
  node::InstallStopHandlers();
  std::string error;
  auto bus = node::JoinBus(options, "roadrig monitor", &error);
  if (!bus) return Fail(error);
  auto control = node::Control::Create(bus.get(), msg::kRoleMonitor, run.parameter_hash,
                                       run.grid.steps, run.grid.exchange_step_ns,
                                       msg::kReadsState | msg::kReadsMetrics, &error);
  auto states = transport::Reader<msg::VehicleState>::Create(bus.get(), &error);
  auto metrics = transport::Reader<msg::RunMetrics>::Create(bus.get(), &error);
  auto statuses = transport::Reader<msg::ProcessStatus>::Create(bus.get(), &error);
  auto status =
      node::StatusReporter::Create(bus.get(), msg::kRoleMonitor, run.grid.exchange_step_ns, &error);
  if (!control || !states || !metrics || !statuses || !status) return Fail(error);
  Statuses heard;
  monitor::TraceWriter trace;
  if (!trace.Open(run.trace_path, /*flush_rows=*/true, &error)) return Fail(error);
  control->Announce(node::kReady);
  status->Set(node::kStatusReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  if (!control->WaitFor({msg::kRolePlant}, node::kStart, barrier, &error)) return Fail(error);
  status->Set(node::kStatusRunning);

  // Every step's state, in order; rows at the output interval.
  std::uint64_t expected = 0;
  std::uint64_t gaps = 0;
  const auto timeout = std::chrono::duration<double>(options.peer_timeout_s);
  auto last_progress = std::chrono::steady_clock::now();
  while (expected <= run.grid.steps) {
    msg::VehicleState s;
    if (!states->Take(&s, std::chrono::milliseconds(100))) {
      if (node::StopRequested())
        return Fail("stopped; the trace up to here is in " + run.trace_path);
      std::string control_error;
      if (!control->Pump(std::chrono::milliseconds(0), &control_error)) return Fail(control_error);
      Hear(statuses.get(), options.run_id, &heard);
      if (std::chrono::steady_clock::now() - last_progress > timeout) {
        return Fail("no state for step " + std::to_string(expected) + " within " +
                    std::to_string(options.peer_timeout_s) + " s; the trace up to there is in " +
                    run.trace_path);
      }
      continue;
    }
    last_progress = std::chrono::steady_clock::now();
    status->BeginStep();
    const std::uint64_t k = s.header().step();
    if (k != expected) gaps += k > expected ? k - expected : 1;
    expected = k + 1;
    if (static_cast<long long>(k) % run.exchange_steps_per_row == 0) {
      if (!trace.Write(ToTraceValues(s, run.grid.Time(k)))) return Fail("cannot write the trace");
    }
    status->EndStep(k + 1);
  }
  if (!trace.Close(&error)) return Fail(error);
  msg::RunMetrics m;
  bool have_metrics = false;
  const auto metrics_deadline = std::chrono::steady_clock::now() + timeout;
  while (!have_metrics && std::chrono::steady_clock::now() < metrics_deadline) {
    have_metrics = metrics->Take(&m, std::chrono::milliseconds(100));
  }
  if (!have_metrics) return Fail("the plant's metrics did not arrive");
  if (!run.summary(m, run.sha256_of_file(run.trace_path))) return Fail("cannot write the summary");
  if (!control->WaitFor({msg::kRolePlant}, node::kEnd, barrier, &error)) return Fail(error);
  // The plant said done before its end; the producers said it after their last sample. A short
  // wait for whatever is still on its way, then the file (what was heard, named by role).
  status->Set(gaps == 0 ? node::kStatusDone : node::kStatusFailed, expected);
  const auto status_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  Hear(statuses.get(), options.run_id, &heard);
  while (std::chrono::steady_clock::now() < status_deadline) {
    bool all_ended = heard.size() >= 4;
    for (const auto& [role, s] : heard) all_ended = all_ended && s.state() >= node::kStatusDone;
    if (all_ended) break;
    msg::ProcessStatus s;
    if (statuses->Take(&s, std::chrono::milliseconds(100)) &&
        msg::RunId(s.header()) == options.run_id) {
      heard[s.header().source_id()] = s;
    }
  }
  if (!WriteStatuses(run.status_path, heard)) return Fail("cannot write " + run.status_path);
  if (gaps != 0) return Fail(std::to_string(gaps) + " state steps missing or out of order");
  std::printf("roadrig monitor: %s\n", run.trace_path.c_str());
  return 0;
}

}  // namespace roadrig::monitor_node
