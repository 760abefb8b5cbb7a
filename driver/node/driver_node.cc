#include "driver/node/driver_node.h"

#include <cstdio>

#include "driver/node/adapters.h"
#include "idl/header.h"
#include "idl/status.h"

namespace roadrig::driver_node {

namespace {
int Fail(const std::string& what) {
  std::fprintf(stderr, "roadrig driver: failed: %s\n", what.c_str());
  return 1;
}
}  // namespace

int RunDriverNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                  const std::string& parameter_hash, double steering_ratio,
                  const OpenLoop& open_loop, const ClosedLoop& closed_loop,
                  const std::array<double, 19>& initial_state) {
  node::InstallStopHandlers();
  std::string error;
  auto bus = node::JoinBus(options, "roadrig driver", &error);
  if (!bus) return Fail(error);
  auto control = node::Control::Create(
      bus.get(), msg::kRoleDriver, parameter_hash, grid.steps, grid.exchange_step_ns,
      closed_loop ? msg::kReadsState : msg::kReadsProgress, &error);
  auto writer = transport::Writer<msg::DriverCommand>::Create(bus.get(), &error);
  // Every reader exists before this process reports ready (the plant waits for them).
  std::unique_ptr<transport::Reader<msg::VehicleState>> states;
  std::unique_ptr<node::Pacer> pacer;
  if (closed_loop) {
    states = transport::Reader<msg::VehicleState>::Create(bus.get(), &error);
  } else {
    pacer = node::Pacer::Create(bus.get(), node::kProducerWindow, &error);
  }
  auto status =
      node::StatusReporter::Create(bus.get(), msg::kRoleDriver, grid.exchange_step_ns, &error);
  if (!control || !writer || (closed_loop ? !states : !pacer) || !status) return Fail(error);
  const auto failed = [&status](const std::string& what) {
    status->Set(node::kStatusFailed);
    return Fail(what);
  };
  if (!node::StartProducing(options, control.get(), status.get(), writer.get(), msg::kReadsDriver,
                            &error)) {
    return failed(error);
  }
  auto publish = [&](std::uint64_t k, double delta) {
    return node::PublishBlocking(
        writer.get(),
        ToDriverCommand(
            delta, steering_ratio,
            msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleDriver)),
        &error);
  };
  if (open_loop) {
    for (std::uint64_t k = 0; k <= grid.steps; ++k) {
      if (node::StopRequested()) return failed("stopped");  // every step, not only waiting
      if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
      status->BeginStep();
      const double delta = open_loop(grid.Time(k));
      status->EndStep(k);
      if (!publish(k, delta)) return failed(error);
    }
    pacer.reset();  // all published: stop reading the state topic
  } else {
    // The initial state answered twice, then one exchange step of transport delay.
    const double first = closed_loop(initial_state);
    if (!publish(0, first) || !publish(1, first)) return failed(error);
    node::VanishWatch plant_watch;
    const auto timeout = std::chrono::duration<double>(options.peer_timeout_s);
    for (std::uint64_t k = 1; k < grid.steps;) {
      msg::VehicleState x;
      const auto start = std::chrono::steady_clock::now();
      bool got = false;
      while (!got) {
        if (node::StopRequested()) return failed("stopped");
        got = states->Take(&x, std::chrono::milliseconds(100));
        // The plant's state writer lost liveliness (200 ms lease) after it was alive.
        if (plant_watch.Vanished(states->alive_writers()) && !got) {
          return failed("the plant vanished (its state writer lost liveliness) at step " +
                        std::to_string(k));
        }
        if (!got && std::chrono::steady_clock::now() - start > timeout) {
          return failed("no state for step " + std::to_string(k) + " within " +
                        std::to_string(options.peer_timeout_s) + " s");
        }
      }
      if (x.header().step() < k) continue;  // state 0: already answered
      if (x.header().step() != k) {
        return failed("state of step " + std::to_string(x.header().step()) + " while waiting for " +
                      std::to_string(k));
      }
      status->BeginStep();
      const double delta = closed_loop(x.state());
      status->EndStep(k + 1);
      if (!publish(k + 1, delta)) return failed(error);
      ++k;
    }
    states.reset();
  }
  if (!node::FinishProducing(grid, control.get(), status.get(), writer.get(), &error)) {
    return failed(error);
  }
  return 0;
}

}  // namespace roadrig::driver_node
