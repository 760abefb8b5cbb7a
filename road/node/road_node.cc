#include "road/node/road_node.h"

#include <cstdio>

#include "idl/header.h"
#include "road/node/adapters.h"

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
                                       grid.exchange_step_ns, msg::kReadsState, &error);
  auto writer = transport::Writer<msg::RoadSample>::Create(bus.get(), &error);
  auto pacer = node::Pacer::Create(bus.get(), node::kProducerWindow, &error);
  if (!control || !writer || !pacer) return Fail(error);
  control->Announce(node::kReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  if (!control->WaitFor({msg::kRolePlant}, node::kStart, barrier, &error)) return Fail(error);
  for (std::uint64_t k = 0; k <= grid.steps; ++k) {
    if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return Fail(error);
    const msg::RoadSample s =
        ToRoadSample(profile(grid.Time(k)),
                     msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleRoad));
    if (!node::PublishBlocking(writer.get(), s, &error)) return Fail(error);
  }
  pacer.reset();  // all published: stop reading the state topic
  if (!node::AwaitEnd(control.get(), writer.get(), &error)) return Fail(error);
  return 0;
}

}  // namespace roadrig::road_node
