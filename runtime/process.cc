#include "runtime/process.h"

#include "runtime/dds_bus.h"
#include "runtime/log.h"
#include "runtime/transport.h"

namespace roadrig::runtime {

std::unique_ptr<Joined> JoinBus(const node::NodeOptions& options,
                                const std::string& participant_name) {
  transport::BusOptions bus;
  bus.domain_id = options.domain_id;
  bus.run_id = options.run_id;
  bus.topic_prefix = options.topic_prefix;
  bus.qos_file = options.qos_file;
  bus.participant_name = participant_name;
  if (options.realtime) {
    bus.liveliness_lease = node::kRealtimeLease;
    bus.never_block = true;
    // The liveliness of a road, monitor or open-loop driver (the normal scheduler) must not
    // lapse on a busy machine: its keeper runs at SCHED_FIFO where permitted.
    if (!options.normal_scheduler) bus.keeper_fifo_priority = transport::kKeeperFifoPriority;
    // Without shared memory in local.xml: a peer SIGKILLed while it held the lock of its
    // shared-memory port leaves it locked, and every send to it then blocks for Fast DDS's 1 s
    // lock timeout, holding the sending endpoint's mutex, so that a plant stalls for seconds
    // and its peers take it for dead. A real-time run must survive a kill.
    bus.participant_profile = "roadrig_realtime_participant";
  }
  bus.peers = options.peers;
  bus.discovery_servers = options.discovery_servers;
  bus.security = options.security;
  auto joined = std::make_unique<DdsBus>(bus);
  log::Info("{} on domain {}, run {}: {}{}", participant_name, options.domain_id, options.run_id,
            transport::DescribeTransports(bus),
            options.security.dir.empty()
                ? std::string()
                : "; DDS Security as '" + options.security.name + "' of " + options.security.dir);
  return joined;
}

int RunRoleProcess(const RoleMaker& make_role, const node::NodeOptions& options,
                   const std::string& participant_name) {
  node::InstallStopHandlers();
  return RunRejoiningRole(
      make_role, [&] { return JoinBus(options, participant_name); }, ArmTeardownWatchdog);
}

}  // namespace roadrig::runtime
