#pragma once
// The common header of every roadrig topic (idl/roadrig.idl): run id, exchange step, simulation
// time in integer nanoseconds, source role; and the names of the roles.

#include <cstdint>
#include <string>

#include "idl/roadrig.h"

namespace roadrig::msg {

/// Longest run id (it must fit CommonHeader::run_id with its terminating NUL).
inline constexpr std::size_t kMaxRunIdLength = 31;

/// A header for step k of an exchange grid of `exchange_step_ns`. Simulation time is k times the
/// step, in integer nanoseconds: never accumulated. `run_id` longer than kMaxRunIdLength is cut.
CommonHeader MakeHeader(const std::string& run_id, std::uint64_t step,
                        std::int64_t exchange_step_ns, Role source);

/// The run id of a header.
std::string RunId(const CommonHeader& header);

/// Whether `role` is one of the four: not kRoleNone, nor a number beyond the enum that a peer's
/// field may hold (an IDL enum field takes whatever 32 bits arrived).
constexpr bool IsRole(Role role) { return role >= kRolePlant && role <= kRoleMonitor; }

/// The name of a role in messages and participant names: "plant", "road", "driver", "monitor";
/// "unknown" for any other number.
const char* RoleName(Role role);

/// The role RoleName calls `name`; kRoleNone for any other name.
Role RoleNamed(const std::string& name);

}  // namespace roadrig::msg
