#include "monitor/node/monitor_node.h"

#include <cstdio>

#include "idl/header.h"
#include "monitor/core/trace_writer.h"
#include "monitor/node/adapters.h"

namespace roadrig::monitor_node {

namespace {
int Fail(const std::string& what) {
  std::fprintf(stderr, "roadrig monitor: failed: %s\n", what.c_str());
  return 1;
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
  if (!control || !states || !metrics) return Fail(error);
  monitor::TraceWriter trace;
  if (!trace.Open(run.trace_path, /*flush_rows=*/true, &error)) return Fail(error);
  control->Announce(node::kReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  if (!control->WaitFor({msg::kRolePlant}, node::kStart, barrier, &error)) return Fail(error);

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
      if (std::chrono::steady_clock::now() - last_progress > timeout) {
        return Fail("no state for step " + std::to_string(expected) + " within " +
                    std::to_string(options.peer_timeout_s) + " s; the trace up to there is in " +
                    run.trace_path);
      }
      continue;
    }
    last_progress = std::chrono::steady_clock::now();
    const std::uint64_t k = s.header().step();
    if (k != expected) gaps += k > expected ? k - expected : 1;
    expected = k + 1;
    if (static_cast<long long>(k) % run.exchange_steps_per_row == 0) {
      if (!trace.Write(ToTraceValues(s, run.grid.Time(k)))) return Fail("cannot write the trace");
    }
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
  if (gaps != 0) return Fail(std::to_string(gaps) + " state steps missing or out of order");
  std::printf("roadrig monitor: %s\n", run.trace_path.c_str());
  return 0;
}

}  // namespace roadrig::monitor_node
