#include "driver/node/driver_common.h"

#include "driver/node/adapters.h"
#include "runtime/header.h"

namespace roadrig::driver_node {

std::unique_ptr<node::Control> MakeDriverControl(runtime::Bus* bus,
                                                 runtime::ProcessContext* process,
                                                 const node::NodeOptions& options,
                                                 const DriverRun& run, std::uint32_t reads) {
  std::unique_ptr<node::Control> control =
      node::Control::Create(bus, process,
                            {msg::kRoleDriver, run.parameter_hash, run.grid.steps,
                             run.grid.exchange_step_ns, reads, options.realtime});
  control->Apply(options);
  return control;
}

std::unique_ptr<runtime::Writer<msg::DriverCommand>> MakeCommandWriter(runtime::Bus* bus,
                                                                       const DriverRun& run) {
  return std::make_unique<runtime::Writer<msg::DriverCommand>>(bus, run.setup.strength);
}

std::unique_ptr<node::StatusReporter> MakeDriverStatus(runtime::Bus* bus,
                                                       runtime::ProcessContext* process,
                                                       const DriverRun& run) {
  return node::StatusReporter::Create(bus, process, msg::kRoleDriver, run.grid.exchange_step_ns);
}

msg::DriverCommand CommandOf(const node::NodeOptions& options, const DriverRun& run,
                             std::uint64_t k, double delta_rad) {
  msg::DriverCommand c = ToDriverCommand(
      delta_rad, run.steering_ratio,
      msg::MakeHeader(options.run_id, k, run.grid.exchange_step_ns, msg::kRoleDriver));
  c.ownership_strength(run.setup.strength);
  return c;
}

runtime::Role::StepResult Failed(const std::string& what, std::string* error) {
  *error = what;
  return runtime::Role::StepResult::kFailed;
}

}  // namespace roadrig::driver_node
