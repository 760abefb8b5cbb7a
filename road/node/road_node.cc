#include "road/node/road_node.h"

#include <algorithm>
#include <cstdio>

#include "road/node/adapters.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/status.h"

namespace roadrig::road_node {

namespace {
int Fail(const std::string& what) {
  log::Error("failed: {}", what);
  return 1;
}
}  // namespace

int RunRoad(runtime::Bus* bus, const node::NodeOptions& options, const node::ExchangeGrid& grid,
            const std::string& parameter_hash, const RoadProfile& profile) {
  std::string error;
  std::unique_ptr<node::Control> control;
  std::unique_ptr<runtime::Writer<msg::RoadSample>> writer;
  std::unique_ptr<node::Pacer> pacer;
  std::unique_ptr<node::StatusReporter> status;
  try {
    control = node::Control::Create(bus, msg::kRoleRoad, parameter_hash, grid.steps,
                                    grid.exchange_step_ns, msg::kReadsProgress, options.realtime);
    writer = std::make_unique<runtime::Writer<msg::RoadSample>>(bus);
    pacer = node::Pacer::Create(bus, node::kProducerWindow, options.realtime);
    status = node::StatusReporter::Create(bus, msg::kRoleRoad, grid.exchange_step_ns);
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  const auto failed = [&status](const std::string& what) {
    status->Set(node::kStatusFailed);
    return Fail(what);
  };
  if (!node::StartProducing(options, control.get(), status.get(), writer.get(), msg::kReadsRoad,
                            &error)) {
    return failed(error);
  }
  std::uint64_t first = 0;
  if (!pacer->FirstStep(options, grid.steps, &first, &error)) return failed(error);
  for (std::uint64_t k = first; k <= grid.steps; ++k) {
    if (bus->stop_requested()) return failed("stopped");  // every step, not only while waiting
    if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
    status->BeginStep();
    const msg::RoadSample s =
        ToRoadSample(profile(grid.Time(k)),
                     msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleRoad));
    status->Measure(k);
    if (!node::PublishBlocking(*bus, writer.get(), s, &error)) return failed(error);
    status->Tick();
  }
  pacer.reset();  // all published: stop reading the progress topic
  if (!node::FinishProducing(grid, control.get(), status.get(), writer.get(), &error)) {
    return failed(error);
  }
  return 0;
}

int RunRoadNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                const std::string& parameter_hash, const RoadProfile& profile) {
  node::InstallStopHandlers();
  std::unique_ptr<runtime::Bus> bus;
  try {
    bus = node::JoinBus(options, "roadrig road");
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  return RunRoad(bus.get(), options, grid, parameter_hash, profile);
}

}  // namespace roadrig::road_node
