// A run as a recorder sees it, from one test process: the plant's control protocol and its
// state topic, the road and driver topics, and the metrics, with a fault injected into the
// state topic's step sequence, so that the monitor's completeness check can be tested against
// real DDS delivery. The values are zeros: the monitor checks steps, not physics.
// usage: fake_run SCENARIO DOMAIN RUN_ID QOS MODE   (MODE: clean, gap, duplicate, reorder)

#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/control.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/node_common.h"
#include "runtime/process.h"
#include "runtime/transport.h"
#include "scenario/scenario.h"

namespace {

template <class T>
bool Publish(roadrig::runtime::Writer<T>* w, const T& sample) {
  for (int tries = 0; tries < 100; ++tries) {  // each try blocks at most 100 ms (QoS)
    if (w->Write(sample)) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace roadrig;
  using namespace std::chrono_literals;
  log::Init("fake_run", log::Level::kInfo);
  if (argc != 6) {
    log::Error("usage: fake_run SCENARIO DOMAIN RUN_ID QOS MODE");
    return 2;
  }
  log::SetRunId(argv[3]);
  const scenario::Scenario s = scenario::LoadScenario(argv[1]);
  const std::string mode = argv[5];
  node::NodeOptions options;
  options.domain_id = std::atoi(argv[2]);
  options.run_id = argv[3];
  options.qos_file = argv[4];
  const auto steps = static_cast<std::uint64_t>(s.exchange_steps());
  const std::int64_t step_ns = std::llround(s.exchange_step_s * 1e9);
  std::string error;
  std::unique_ptr<runtime::Joined> bus;
  std::unique_ptr<node::Control> control;
  std::unique_ptr<runtime::Writer<msg::VehicleState>> state;
  std::unique_ptr<runtime::Writer<msg::RoadSample>> road;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> driver;
  std::unique_ptr<runtime::Writer<msg::RunMetrics>> metrics;
  std::unique_ptr<runtime::Writer<msg::PlantReport>> report;
  try {
    bus = runtime::JoinBus(options, "fake run");
    control = node::Control::Create(
        bus.get(), bus.get(),
        {msg::kRolePlant, scenario::Sha256Hex(scenario::CanonicalJson(s.resolved)), steps, step_ns,
         0, false});
    state = std::make_unique<runtime::Writer<msg::VehicleState>>(bus.get());
    road = std::make_unique<runtime::Writer<msg::RoadSample>>(bus.get());
    driver = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus.get());
    metrics = std::make_unique<runtime::Writer<msg::RunMetrics>>(bus.get());
    report = std::make_unique<runtime::Writer<msg::PlantReport>>(bus.get());
  } catch (const runtime::Error& e) {
    log::Error("{}", e.what());
    return 1;
  }
  control->Announce(msg::kCommandReady);
  if (control->WaitFor({msg::kRoleMonitor}, msg::kCommandReady, 20s, &error) !=
          node::WaitOutcome::kDone ||
      control->admission().Admit() == 0 || !state->WaitForReaders(1, 20s)) {
    log::Error("no monitor: {}", error);
    return 1;
  }
  control->Announce(msg::kCommandStart);
  // The state topic's steps, with the fault of MODE.
  std::vector<std::uint64_t> order;
  for (std::uint64_t k = 0; k <= steps; ++k) {
    if (mode == "gap" && k >= 100 && k < 105) continue;  // 5 steps missing
    if (mode == "reorder" && k == 300) continue;         // 300 comes after 301
    order.push_back(k);
    if (mode == "duplicate" && k == 200) order.push_back(k);
    if (mode == "reorder" && k == 301) order.push_back(300);
  }
  std::uint64_t next_input = 0;
  for (const std::uint64_t k : order) {
    for (; next_input <= k; ++next_input) {  // the inputs are complete, in order
      msg::RoadSample r;
      r.header(msg::MakeHeader(options.run_id, next_input, step_ns, msg::kRoleRoad));
      msg::DriverCommand d;
      d.header(msg::MakeHeader(options.run_id, next_input, step_ns, msg::kRoleDriver));
      if (!Publish(road.get(), r) || !Publish(driver.get(), d)) return 1;
    }
    msg::VehicleState v;
    v.header(msg::MakeHeader(options.run_id, k, step_ns, msg::kRolePlant));
    if (!Publish(state.get(), v)) return 1;
  }
  msg::RunMetrics m;
  m.header(msg::MakeHeader(options.run_id, steps, step_ns, msg::kRolePlant));
  metrics->Write(m);
  msg::PlantReport p;  // a lockstep run's account: nothing late, held or refused
  p.header(msg::MakeHeader(options.run_id, steps, step_ns, msg::kRolePlant));
  p.clock(msg::kClockLockstep);
  p.on_missing(msg::kOnMissingHold);
  report->Write(p);
  report->Flush(5s);
  state->Flush(5s);
  road->Flush(5s);
  driver->Flush(5s);
  metrics->Flush(5s);
  control->Announce(msg::kCommandEnd);
  control->Pump(500ms, &error);
  return 0;
}
