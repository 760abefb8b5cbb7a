#include "runtime/header.h"

#include <algorithm>
#include <cstring>

namespace roadrig::msg {

CommonHeader MakeHeader(const std::string& run_id, std::uint64_t step,
                        std::int64_t exchange_step_ns, std::uint32_t source_id) {
  CommonHeader h;
  std::array<char, 32> id{};
  std::memcpy(id.data(), run_id.data(), std::min(run_id.size(), kMaxRunIdLength));
  h.run_id(id);
  h.step(step);
  h.sim_time_ns(static_cast<std::int64_t>(step) * exchange_step_ns);
  h.source_id(source_id);
  return h;
}

std::string RunId(const CommonHeader& header) {
  const std::array<char, 32>& id = header.run_id();
  return std::string(id.data(), strnlen(id.data(), id.size()));
}

}  // namespace roadrig::msg
