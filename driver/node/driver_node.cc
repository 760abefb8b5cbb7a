#include "driver/node/driver_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/node/adapters.h"
#include "runtime/header.h"
#include "runtime/status.h"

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
                  const std::array<double, 19>& initial_state, const DriverSetup& setup,
                  HumanInput* human) {
  node::InstallStopHandlers();
  const bool answers = closed_loop || human != nullptr || setup.answer_states;
  std::string error;
  auto bus = node::JoinBus(options, "roadrig driver", &error);
  if (!bus) return Fail(error);
  auto control = node::Control::Create(bus.get(), msg::kRoleDriver, parameter_hash, grid.steps,
                                       grid.exchange_step_ns,
                                       answers ? msg::kReadsState : msg::kReadsProgress, &error);
  auto writer = transport::Writer<msg::DriverCommand>::Create(bus.get(), &error, setup.strength);
  // Every reader exists before this process reports ready (the plant waits for them).
  std::unique_ptr<transport::Reader<msg::VehicleState>> states;
  std::unique_ptr<node::Pacer> pacer;
  if (answers) {
    states = transport::Reader<msg::VehicleState>::Create(bus.get(), &error);
  } else {
    pacer = node::Pacer::Create(bus.get(), node::kProducerWindow, &error);
  }
  auto status =
      node::StatusReporter::Create(bus.get(), msg::kRoleDriver, grid.exchange_step_ns, &error);
  if (!control || !writer || (answers ? !states : !pacer) || !status) return Fail(error);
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
    return node::PublishBlocking(writer.get(), last, &error);
  };
  if (!answers) {
    std::uint64_t first = 0;
    if (!pacer->FirstStep(options, grid.steps, "driver", &first, &error)) return failed(error);
    for (std::uint64_t k = first; k <= grid.steps; ++k) {
      if (node::StopRequested()) return failed("stopped");  // every step, not only waiting
      if (!pacer->Allow(k, writer.get(), options.peer_timeout_s, &error)) return failed(error);
      status->BeginStep();
      const double delta = open_loop(grid.Time(k));
      status->Measure(k);
      if (!publish(k, delta)) return failed(error);
      status->Tick();
    }
    pacer.reset();  // all published: stop reading the progress topic
  } else {
    // The command of step k for the state of step k - 1 (x_0 for steps 0 and 1).
    const auto command = [&](std::uint64_t k, const std::array<double, 19>& x) {
      if (closed_loop) return closed_loop(x);
      if (human != nullptr) return human->delta_rad();
      return open_loop(grid.Time(k));
    };
    const auto poll = [&](std::uint64_t k) {
      if (human == nullptr) return true;
      if (!human->Poll(grid.Time(k), &error)) return false;
      if (human->engaged() && !writer) {
        writer = transport::Writer<msg::DriverCommand>::Create(bus.get(), &error, setup.strength);
        if (!writer) return false;
        std::fprintf(stderr, "roadrig driver: taking over at step %llu (strength %u)\n",
                     static_cast<unsigned long long>(k), setup.strength);
      } else if (!human->engaged() && writer) {
        // Every reader has our last commands first (a monitor may lag behind the plant), then
        // the writer goes: unmatched at once, the next strongest driver owns the topic.
        writer->Flush(std::chrono::milliseconds(250));
        writer.reset();
        if (sent) {
          std::fprintf(stderr, "roadrig driver: handing back at step %llu\n",
                       static_cast<unsigned long long>(k));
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
    node::VanishWatch plant_watch(options.realtime ? node::kRealtimeVanishGrace
                                                   : node::kVanishGrace);
    const auto timeout = std::chrono::duration<double>(options.peer_timeout_s);
    while (k < grid.steps) {
      msg::VehicleState x;
      const auto start = std::chrono::steady_clock::now();
      bool got = false;
      while (!got) {
        if (node::StopRequested()) return failed("stopped");
        got = states->Take(&x, std::chrono::milliseconds(100));
        // No state for 100 ms: the plant may be waiting for our last command, dropped by its
        // reader while another driver still owned the topic (a person handing back). Sent
        // again; a reader that has it counts the copy as a re-send, not a second sample.
        if (!got && sent && writer && !node::PublishBlocking(writer.get(), last, &error)) {
          return failed(error);
        }
        // The plant's state writer lost liveliness after it was alive.
        if (plant_watch.Vanished(states->alive_writers()) && !got) {
          return failed("the plant vanished (its state writer lost liveliness) at step " +
                        std::to_string(k));
        }
        if (!got && std::chrono::steady_clock::now() - start > timeout) {
          return failed("no state for step " + std::to_string(k) + " within " +
                        std::to_string(options.peer_timeout_s) + " s");
        }
      }
      const std::uint64_t s = x.header().step();
      if (k == 0 && options.rejoin) {
        k = s;
        std::fprintf(stderr, "roadrig driver: rejoining at step %llu\n",
                     static_cast<unsigned long long>(s + 1));
      }
      if (s < k) continue;  // state 0: already answered
      if (s != k && !sent) {
        // Nothing of ours on the topic yet (a person watching, not steering): the states before
        // were not ours to answer. Joined after the plant's start (its barrier waits for one
        // ready driver, not for every one), or a state writer that dropped some in real time.
        if (k <= 1) {
          std::fprintf(stderr, "roadrig driver: watching from step %llu\n",
                       static_cast<unsigned long long>(s));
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

}  // namespace roadrig::driver_node
