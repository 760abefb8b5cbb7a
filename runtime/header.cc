#include "runtime/header.h"

#include <algorithm>
#include <cstring>

namespace roadrig::msg {

CommonHeader MakeHeader(const std::string& run_id, std::uint64_t step,
                        std::int64_t exchange_step_ns, Role source) {
  CommonHeader h;
  std::array<char, 32> id{};
  std::memcpy(id.data(), run_id.data(), std::min(run_id.size(), kMaxRunIdLength));
  h.run_id(id);
  h.step(step);
  h.sim_time_ns(static_cast<std::int64_t>(step) * exchange_step_ns);
  h.source_id(source);
  return h;
}

std::string RunId(const CommonHeader& header) {
  const std::array<char, 32>& id = header.run_id();
  return std::string(id.data(), strnlen(id.data(), id.size()));
}

const char* RoleName(Role role) {
  switch (role) {
    case kRolePlant:
      return "plant";
    case kRoleRoad:
      return "road";
    case kRoleDriver:
      return "driver";
    case kRoleMonitor:
      return "monitor";
    default:
      return "unknown";
  }
}

Role RoleNamed(const std::string& name) {
  for (const Role role : {kRolePlant, kRoleRoad, kRoleDriver, kRoleMonitor}) {
    if (name == RoleName(role)) return role;
  }
  return kRoleNone;
}

}  // namespace roadrig::msg
