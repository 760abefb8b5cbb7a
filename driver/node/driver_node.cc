#include "driver/node/driver_node.h"

#include <variant>

#include "driver/node/answering_driver.h"
#include "driver/node/open_loop_driver.h"
#include "runtime/lifecycle.h"

namespace roadrig::driver_node {

bool AnswersStates(const DriverRun& run) {
  return !std::holds_alternative<OpenLoop>(run.law) || run.setup.answer_states;
}

int RunDriver(runtime::Joined* bus, const node::NodeOptions& options, const DriverRun& run) {
  if (AnswersStates(run)) {
    AnsweringDriver role(options, run);
    return runtime::RunRole(&role, bus);
  }
  OpenLoopDriver role(options, run);
  return runtime::RunRole(&role, bus);
}

int RunDriver(const runtime::BusJoiner& join, const node::NodeOptions& options,
              const DriverRun& run) {
  return runtime::RunRejoiningRole(DriverRoleMaker(options, run), join);
}

runtime::RoleMaker DriverRoleMaker(const node::NodeOptions& options, const DriverRun& run) {
  return AnswersStates(run) ? runtime::MakerOf<AnsweringDriver>(options, run)
                            : runtime::MakerOf<OpenLoopDriver>(options, run);
}

}  // namespace roadrig::driver_node
