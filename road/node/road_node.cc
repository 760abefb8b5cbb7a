#include "road/node/road_node.h"

#include <algorithm>
#include <cstdio>

#include "road/node/adapters.h"
#include "runtime/header.h"
#include "runtime/status.h"

namespace roadrig::road_node {

namespace {
int Fail(const std::string& what) {
  std::fprintf(stderr, "roadrig road: failed: %s\n", what.c_str());
  return 1;
}
}  // namespace

int RunRoadNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                const std::string& parameter_hash,
                const std::function<road::WheelRoad(double t_s)>& profile) {
  node::InstallStopHandlers();
  std::string error;
  auto bus = node::JoinBus(options, "roadrig road", &error);
  if (!bus) return Fail(error);
  auto control = node::Control::Create(bus.get(), msg::kRoleRoad, parameter_hash, grid.steps,
                                       grid.exchange_step_ns, msg::kReadsProgress, &error);
  auto writer = transport::Writer<msg::RoadSample>::Create(bus.get(), &error);
  auto pacer = node::Pacer::Create(bus.get(), node::kProducerWindow, &error);
  auto status =
      node::StatusReporter::Create(bus.get(), msg::kRoleRoad, grid.exchange_step_ns, &error);
  if (!control || !writer || !pacer || !status) return Fail(error);
  const auto failed = [&status](const std::string& what) {
    status->Set(node::kStatusFailed);
    return Fail(what);
  };
  if (!node::StartProducing(options, control.get(), status.get(), writer.get(), msg::kReadsRoad,
                            &error)) {
    return failed(error);
  }
  std::uint64_t first = 0;
  if (!pacer->FirstStep(options, grid.steps, "road", &first, &error)) return failed(error);
  for (std::uint64_t k = first; k <= grid.steps; ++k) {
    if (node::StopRequested()) return failed("stopped");  // every step, not only while waiting
    if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
    status->BeginStep();
    const msg::RoadSample s =
        ToRoadSample(profile(grid.Time(k)),
                     msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleRoad));
    status->Measure(k);
    if (!node::PublishBlocking(writer.get(), s, &error)) return failed(error);
    status->Tick();
  }
  pacer.reset();  // all published: stop reading the state topic
  if (!node::FinishProducing(grid, control.get(), status.get(), writer.get(), &error)) {
    return failed(error);
  }
  return 0;
}

}  // namespace roadrig::road_node
