#pragma once
// The driver process (`roadrig driver`): open loop, a steering profile published for every
// exchange step; closed loop, delta_k+1 = g(x_k) from the state topic, and delta_0 = delta_1 =
// g(x_0) at the start (docs/model.md 10); or a person at a wheel or keyboard (HumanInput).
//
// The driver topic has exclusive ownership: of several driver processes, the strongest alive
// one steers. A driver that may be taken over from answers the plant's states (command k + 1 on
// state k) instead of running ahead, so that the owner can change at any step.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>

#include "runtime/lifecycle.h"
#include "runtime/producer.h"

namespace roadrig::driver_node {

/// An open-loop profile: the road-wheel angle at t.
using OpenLoop = std::function<double(double t_s)>;
/// A closed-loop law: the road-wheel angle for a plant state (19 entries, docs/model.md 4 order).
using ClosedLoop = std::function<double(const std::array<double, 19>& state)>;

/// A person steering: polled once per exchange step, never blocking.
class HumanInput {
 public:
  virtual ~HumanInput() = default;
  /// Takes the input that arrived (a recording: the events up to simulation time `t_s`);
  /// false with `error` when the device failed or the person quit.
  virtual bool Poll(double t_s, std::string* error) = 0;
  /// The road-wheel angle asked for now.
  virtual double delta_rad() const = 0;
  /// Whether the person steers now (takes over); otherwise this process hands back.
  virtual bool engaged() const = 0;
};

/// How a driver process takes part in a run.
struct DriverSetup {
  std::uint32_t strength = 10;  ///< ownership strength on the driver topic
  bool answer_states = false;   ///< open loop: answer every state rather than run ahead
};

/// What steers: an open-loop profile, a closed-loop law, or a person (not owned).
using SteeringLaw = std::variant<OpenLoop, ClosedLoop, HumanInput*>;

/// What the driver role needs of a scenario.
struct DriverRun {
  node::ExchangeGrid grid;
  std::string parameter_hash;
  double steering_ratio = 1.0;             ///< i_s: DriverCommand reports i_s * delta
  std::array<double, 19> initial_state{};  ///< x_0 of the scenario
  SteeringLaw law;
  DriverSetup setup;
};

/// Whether the driver of `run` answers the plant's states (command k + 1 on state k: a
/// closed-loop law, a person, or an open-loop profile with setup.answer_states; the role
/// AnsweringDriver of driver/node/answering_driver.h) rather than run ahead inside the
/// producers' window (an open-loop profile; OpenLoopDriver of driver/node/open_loop_driver.h).
bool AnswersStates(const DriverRun& run);

/// Runs the driver role of `run` (AnswersStates) on `bus`. A person's writer exists only while
/// engaged (deleting it hands the topic back to the next strongest driver at once). Exit codes:
/// 0 done, 1 failed.
int RunDriver(runtime::Joined* bus, const node::NodeOptions& options, const DriverRun& run);

/// The same on the buses of `join`, joining again as a process does (runtime::RunRejoiningRole).
int RunDriver(const runtime::BusJoiner& join, const node::NodeOptions& options,
              const DriverRun& run);

/// The driver role, made anew for each participant a process joins with
/// (runtime::RunRejoiningRole); the arguments must outlive the maker. A process runs it
/// with driver/node/driver_process.h.
runtime::RoleMaker DriverRoleMaker(const node::NodeOptions& options, const DriverRun& run);

}  // namespace roadrig::driver_node
