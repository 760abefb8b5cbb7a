#include "road/node/road_node.h"

#include <cstdio>

#include "idl/header.h"
#include "idl/status.h"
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
  control->Announce(node::kReady);
  status->Set(node::kStatusReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  if (!control->WaitFor({msg::kRolePlant}, node::kStart, barrier, &error)) return failed(error);
  // Every reader of the road topic heard so far (the plant, a monitor) matched before step 0, so
  // that none misses the first samples.
  if (!node::AwaitReaders(control.get(), writer.get(), msg::kReadsRoad, options.monitor_required,
                          barrier, &error)) {
    return failed(error);
  }
  status->Set(node::kStatusRunning);
  for (std::uint64_t k = 0; k <= grid.steps; ++k) {
    if (node::StopRequested()) return failed("stopped");  // every step, not only while waiting
    if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
    status->BeginStep();
    const msg::RoadSample s =
        ToRoadSample(profile(grid.Time(k)),
                     msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleRoad));
    status->EndStep(k);
    if (!node::PublishBlocking(writer.get(), s, &error)) return failed(error);
  }
  pacer.reset();  // all published: stop reading the state topic
  status->Set(node::kStatusDone, grid.steps + 1);
  status->Flush();
  if (!node::AwaitEnd(control.get(), writer.get(), &error)) return failed(error);
  // Every sample acknowledged by every reader before the writer goes: the plant has them all by
  // its end, a monitor may still be catching up (and over UDP repairing a lost packet).
  if (!writer->Flush(std::chrono::seconds(5)))
    return failed("the last samples were not acknowledged");
  return 0;
}

}  // namespace roadrig::road_node
