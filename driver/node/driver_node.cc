#include "driver/node/driver_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/node/adapters.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/status.h"

namespace roadrig::driver_node {

namespace {
int Fail(const std::string& what) {
  log::Error("failed: {}", what);
  return 1;
}
}  // namespace

int RunDriver(runtime::Bus* bus, const node::NodeOptions& options, const DriverRun& run) {
  const node::ExchangeGrid& grid = run.grid;
  const DriverSetup& setup = run.setup;
  const double steering_ratio = run.steering_ratio;
  const std::array<double, 19>& initial_state = run.initial_state;
  const OpenLoop* open_loop_law = std::get_if<OpenLoop>(&run.law);
  const ClosedLoop* closed_loop_law = std::get_if<ClosedLoop>(&run.law);
  HumanInput* human =
      std::holds_alternative<HumanInput*>(run.law) ? std::get<HumanInput*>(run.law) : nullptr;
  const bool answers = closed_loop_law != nullptr || human != nullptr || setup.answer_states;
  std::string error;
  std::unique_ptr<node::Control> control;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> writer;
  // Every reader exists before this process reports ready (the plant waits for them).
  std::unique_ptr<runtime::Reader<msg::VehicleState>> states;
  std::unique_ptr<node::Pacer> pacer;
  std::unique_ptr<node::StatusReporter> status;
  try {
    control = node::Control::Create(
        bus, msg::kRoleDriver, run.parameter_hash, grid.steps, grid.exchange_step_ns,
        answers ? msg::kReadsState : msg::kReadsProgress, options.realtime);
    writer = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus, setup.strength);
    if (answers) {
      states = std::make_unique<runtime::Reader<msg::VehicleState>>(bus);
    } else {
      pacer = node::Pacer::Create(bus, node::kProducerWindow, options.realtime);
    }
    status = node::StatusReporter::Create(bus, msg::kRoleDriver, grid.exchange_step_ns);
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  const auto failed = [&status](const std::string& what) {
    status->Set(node::kStatusFailed);
    return Fail(what);
  };
  if (!node::StartProducing(options, control.get(), status.get(), writer.get(), msg::kReadsDriver,
                            &error)) {
    return failed(error);
  }
  msg::DriverCommand last;  // the newest command sent
  bool sent = false;
  auto publish = [&](std::uint64_t k, double delta) {
    if (!writer) return true;  // a person who handed back
    last = ToDriverCommand(
        delta, steering_ratio,
        msg::MakeHeader(options.run_id, k, grid.exchange_step_ns, msg::kRoleDriver));
    last.ownership_strength(setup.strength);
    sent = true;
    return node::PublishBlocking(*bus, writer.get(), last, &error);
  };
  if (!answers) {
    std::uint64_t first = 0;
    if (!pacer->FirstStep(options, grid.steps, &first, &error)) return failed(error);
    for (std::uint64_t k = first; k <= grid.steps; ++k) {
      if (bus->stop_requested()) return failed("stopped");  // every step, not only waiting
      if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
      status->BeginStep();
      const double delta = (*open_loop_law)(grid.Time(k));
      status->Measure(k);
      if (!publish(k, delta)) return failed(error);
      status->Tick();
    }
    pacer.reset();  // all published: stop reading the progress topic
  } else {
    // The command of step k for the state of step k - 1 (x_0 for steps 0 and 1).
    const auto command = [&](std::uint64_t k, const std::array<double, 19>& x) {
      if (closed_loop_law != nullptr) return (*closed_loop_law)(x);
      if (human != nullptr) return human->delta_rad();
      return (*open_loop_law)(grid.Time(k));
    };
    const auto poll = [&](std::uint64_t k) {
      if (human == nullptr) return true;
      if (!human->Poll(grid.Time(k), &error)) return false;
      if (human->engaged() && !writer) {
        try {
          writer = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus, setup.strength);
        } catch (const runtime::Error& e) {
          error = e.what();
          return false;
        }
        log::Info("taking over at step {} (strength {})", k, setup.strength);
      } else if (!human->engaged() && writer) {
        // Every reader has our last commands first (a monitor may lag behind the plant), then
        // the writer goes: unmatched at once, the next strongest driver owns the topic.
        writer->Flush(std::chrono::milliseconds(250));
        writer.reset();
        if (sent) {
          log::Info("handing back at step {}", k);
        }
        sent = false;
      }
      return true;
    };
    std::uint64_t k = 1;
    if (!options.rejoin) {
      // The initial state answered twice, then one exchange step of transport delay.
      // Closed loop: delta_0 = delta_1 = g(x_0); an open-loop or human law at t_0 and t_1.
      if (!poll(0)) return failed(error);
      const double first = command(0, initial_state);
      if (!publish(0, first)) return failed(error);
      if (!poll(1)) return failed(error);
      if (!publish(1, command(1, initial_state))) return failed(error);
    } else {
      k = 0;  // taken up from the first state heard
    }
    node::VanishWatch plant_watch(
        &bus->clock(), options.realtime ? node::kRealtimeVanishGrace : node::kVanishGrace);
    const auto timeout = std::chrono::duration<double>(options.peer_timeout_s);
    while (k < grid.steps) {
      msg::VehicleState x;
      const auto start = bus->clock().Now();
      bool got = false;
      while (!got) {
        if (bus->stop_requested()) return failed("stopped");
        got = states->Take(&x, std::chrono::milliseconds(100));
        // No state for 100 ms: the plant may be waiting for our last command, dropped by its
        // reader while another driver still owned the topic (a person handing back). Sent
        // again; a reader that has it counts the copy as a re-send, not a second sample.
        if (!got && sent && writer && !node::PublishBlocking(*bus, writer.get(), last, &error)) {
          return failed(error);
        }
        // The plant's state writer lost liveliness after it was alive.
        if (plant_watch.Vanished(states->alive_writers()) && !got) {
          return failed("the plant vanished (its state writer lost liveliness) at step " +
                        std::to_string(k));
        }
        if (!got && bus->clock().Now() - start > timeout) {
          return failed("no state for step " + std::to_string(k) + " within " +
                        std::to_string(options.peer_timeout_s) + " s");
        }
      }
      const std::uint64_t s = x.header().step();
      if (k == 0 && options.rejoin) {
        k = s;
        log::Info("rejoining at step {}", s + 1);
      }
      if (s < k) continue;  // state 0: already answered
      if (s != k && !sent) {
        // Nothing of ours on the topic yet (a person watching, not steering): the states before
        // were not ours to answer. Joined after the plant's start (its barrier waits for one
        // ready driver, not for every one), or a state writer that dropped some in real time.
        if (k <= 1) {
          log::Info("watching from step {}", s);
        }
        k = s;
      } else if (s != k) {
        // In real time the state writer keeps its last 1024 and never blocks: states may be
        // lost to a driver that fell far behind; it answers from the next one it has (the plant
        // held the steps between). A short backlog is answered state by state, so that the
        // topic stays complete for the recording; the late answers count as late arrivals.
        if (!options.realtime) {
          return failed("state of step " + std::to_string(s) + " while waiting for " +
                        std::to_string(k));
        }
        k = s;
      }
      if (!poll(k + 1)) return failed(error);
      status->BeginStep();
      const double delta = command(k + 1, x.state());
      status->Measure(k + 1);
      if (!publish(k + 1, delta)) return failed(error);
      status->Tick();  // after the command: the status never delays it
      ++k;
    }
    states.reset();
  }
  if (!writer) {
    // A person who handed back: nothing of ours to flush; wait for the end with the others.
    status->Set(node::kStatusDone, grid.steps + 1);
    status->Flush();
    if (!control->WaitFor({msg::kRolePlant}, node::kEnd,
                          std::chrono::milliseconds(std::llround(options.peer_timeout_s * 1000)),
                          &error)) {
      return failed(error);
    }
    return 0;
  }
  if (!node::FinishProducing(grid, control.get(), status.get(), writer.get(), &error)) {
    return failed(error);
  }
  return 0;
}

int RunDriverNode(const node::NodeOptions& options, const DriverRun& run) {
  node::InstallStopHandlers();
  std::unique_ptr<runtime::Bus> bus;
  try {
    bus = node::JoinBus(options, "roadrig driver");
  } catch (const runtime::Error& e) {
    return Fail(e.what());
  }
  return RunDriver(bus.get(), options, run);
}

}  // namespace roadrig::driver_node
